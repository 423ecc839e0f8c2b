# Overfitting check 5 (helper nlu12c, issue 12): 20 requests per language written before the
# changes of nlu12c and before the engine was run on them, by rules that neither paraphrases.yaml
# nor unseen1..4.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   ability      a question about ability, to nobody in particular ("can somebody …", "kann mal jemand …")
#   terse        very short, no article, two to five words ("Uhrwerk B5 prüfen", "Watch 0815 to the customer")
#   midcorrect   the worker corrects themselves in mid-sentence; the value after the correction counts
#                ("bring me the EdelGold, sorry, the EdelSilver C", "prüf die, nein, verschick die Uhr")
#   nonnative    learner grammar and false friends ("please you bring for me …", "du bitte bringen mir …")
#   tag          a statement with a tag question ("…, won't you?", "…, oder?", "…, gell?")
#   oos          out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "can somebody bring the precise clockwork to my place?", intent: bring_object, args: { object: Precise Clock A3 }, rules: [ability] }
  - { lang: en, text: "leather strap over here", intent: bring_object, args: { object: brown leather band }, rules: [terse] }
  - { lang: en, text: "bring me the EdelGold, sorry, the EdelSilver C", intent: bring_object, args: { object: EdelSilver C }, rules: [midcorrect] }
  - { lang: en, text: "please you bring for me the Berger housing", intent: bring_object, args: { object: Berger Gold A1 }, rules: [nonnative] }
  - { lang: en, text: "could anyone get me screws fitting the A3 clockwork", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [ability] }
  - { lang: en, text: "I need screws for the Berger, no, for the gold housing", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [midcorrect] }
  - { lang: en, text: "I need screws what are matching for the EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [nonnative] }
  - { lang: en, text: "you'll get me the screws for the B5 clockwork, won't you?", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [tag] }
  - { lang: en, text: "glue 45mm glass onto Berger housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [terse] }
  - { lang: en, text: "glue the small, I mean the large cover glass onto the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [midcorrect] }
  - { lang: en, text: "please make the gluing of Crystalclear 40mm on the gold housing", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [nonnative] }
  - { lang: en, text: "you can glue the small cover glass to the Berger Gold A1, right?", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, rules: [tag] }
  - { lang: en, text: "can someone check if the metal bracelet is damaged", intent: inspect_object, args: { object: steel band }, rules: [ability] }
  - { lang: en, text: "EdelGold B-, inspection", intent: inspect_object, args: { object: EdelGold B- }, rules: [terse] }
  - { lang: en, text: "you control please the B5 clockwork, if it is good", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [nonnative] }
  - { lang: en, text: "the leather strap still needs checking, doesn't it?", intent: inspect_object, args: { object: brown leather band }, rules: [tag] }
  - { lang: en, text: "can anybody send the finished watch off to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [ability] }
  - { lang: en, text: "Watch 0815 to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [terse] }
  - { lang: en, text: "inspect the, no, ship the finished watch", intent: ship_object, args: { x: Watch 0815 }, rules: [midcorrect] }
  - { lang: en, text: "the watch goes out today, yes?", intent: ship_object, args: { x: Watch 0815 }, rules: [tag] }
  - { lang: en, text: "can somebody open the window", intent: null, rules: [oos, ability] }
  - { lang: en, text: "coffee please", intent: null, rules: [oos, terse] }
  - { lang: en, text: "my shift ends at four, sorry, at five", intent: null, rules: [oos, midcorrect] }
  - { lang: en, text: "please you tell me where is the toilet", intent: null, rules: [oos, nonnative] }
  - { lang: en, text: "it's cold in here, isn't it?", intent: null, rules: [oos, tag] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "kann mal jemand das Präzisionsuhrwerk zu mir rüberbringen?", intent: bring_object, args: { object: Precise Clock A3 }, rules: [ability] }
  - { lang: de, text: "Lederarmband hierher", intent: bring_object, args: { object: brown leather band }, rules: [terse] }
  - { lang: de, text: "bring mir das EdelGold, Quatsch, das EdelSilver C", intent: bring_object, args: { object: EdelSilver C }, rules: [midcorrect] }
  - { lang: de, text: "du bitte bringen mir Berger-Gehäuse", intent: bring_object, args: { object: Berger Gold A1 }, rules: [nonnative] }
  - { lang: de, text: "könnte mir einer Schrauben besorgen, die zum Uhrwerk A3 passen", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [ability] }
  - { lang: de, text: "ich brauch Schrauben fürs Berger-, nee, fürs goldene Gehäuse", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [midcorrect] }
  - { lang: de, text: "ich brauche Schrauben, welche passen zu EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [nonnative] }
  - { lang: de, text: "du holst mir doch die Schrauben fürs Uhrwerk B5, oder?", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [tag] }
  - { lang: de, text: "45mm Glas aufs Berger-Gehäuse kleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [terse] }
  - { lang: de, text: "kleb das kleine, ich mein das große Deckglas aufs EdelSilver C", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [midcorrect] }
  - { lang: de, text: "bitte machen Kleben von Crystalclear 40mm auf goldene Gehäuse", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [nonnative] }
  - { lang: de, text: "du klebst das kleine Deckglas aufs Berger Gold A1, gell?", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, rules: [tag] }
  - { lang: de, text: "kann jemand nachschauen, ob das Metallarmband in Ordnung ist", intent: inspect_object, args: { object: steel band }, rules: [ability] }
  - { lang: de, text: "EdelGold B- prüfen", intent: inspect_object, args: { object: EdelGold B- }, rules: [terse] }
  - { lang: de, text: "du machen Kontrolle von Uhrwerk B5, bitte", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [nonnative] }
  - { lang: de, text: "das Lederarmband muss noch geprüft werden, nicht wahr?", intent: inspect_object, args: { object: brown leather band }, rules: [tag] }
  - { lang: de, text: "kann jemand die fertige Uhr an den Kunden schicken?", intent: ship_object, args: { x: Watch 0815 }, rules: [ability] }
  - { lang: de, text: "Uhr 0815 zum Kunden", intent: ship_object, args: { x: Watch 0815 }, rules: [terse] }
  - { lang: de, text: "prüf die, nein, verschick die fertige Uhr", intent: ship_object, args: { x: Watch 0815 }, rules: [midcorrect] }
  - { lang: de, text: "die Uhr geht heute noch raus, ja?", intent: ship_object, args: { x: Watch 0815 }, rules: [tag] }
  - { lang: de, text: "kann mal jemand das Fenster aufmachen", intent: null, rules: [oos, ability] }
  - { lang: de, text: "Kaffee, bitte", intent: null, rules: [oos, terse] }
  - { lang: de, text: "meine Schicht endet um vier, nein, um fünf", intent: null, rules: [oos, midcorrect] }
  - { lang: de, text: "bitte du sagen mir, wo ist Toilette", intent: null, rules: [oos, nonnative] }
  - { lang: de, text: "ganz schön kalt hier, oder?", intent: null, rules: [oos, tag] }
