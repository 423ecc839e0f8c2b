# Overfitting check 7 (helper nlu12e, issue 12): 20 requests per language written before the changes
# of nlu12e and before the engine was run on them, by rules that neither paraphrases.yaml nor
# unseen1..6.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   asr            speech-recogniser output: lower case, no punctuation, a homophone ("too" for "to"),
#                  a dropped short word, a name split in two ("edel silver", "deck glas"), numbers as words
#   telegraphic    a note in shop-floor shorthand with symbols ("Precise Clock B5 → my workplace, thx",
#                  "Crystalclear 45mm + Berger Gold A1, glue")
#   permission     asked as permission ("may I have …", "is it alright if …", "darf ich …")
#   needs          what the object still needs ("needs shipping", "could do with a check",
#                  "könnte eine Kontrolle vertragen", "wartet nur noch auf …")
#   later          a time in the future ("after the break", "at the start of the next shift",
#                  "nach der Pause", "morgen früh als Erstes")
#   actioncompound a compound noun naming the action ("inspection order", "screw delivery",
#                  "Prüfauftrag", "Schraubenlieferung", "Versandwunsch")
#   anaphora       the object named by what happened to it ("the one you just brought", "that same
#                  glass", "das, was du gerade gebracht hast"); the discourse memory holds it
#   mixed          words of the other language in the sentence ("the Uhrwerk B5", "shippen", "gluen")
#   oos            out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "may I have the leather strap at my workplace please", intent: bring_object, args: { object: brown leather band }, rules: [permission] }
  - { lang: en, text: "bring me steel bracelet too my desk", intent: bring_object, args: { object: steel band }, rules: [asr] }
  - { lang: en, text: "Precise Clock B5 → my workplace, thx", intent: bring_object, args: { object: Precise Clock B5 }, rules: [telegraphic] }
  - { lang: en, text: "after the break I'll need the EdelGold B- at my bench", intent: bring_object, args: { object: EdelGold B- }, rules: [later] }
  - { lang: en, text: "a screw delivery for the EdelSilver C and the B5 clockwork", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, rules: [actioncompound] }
  - { lang: en, text: "the Berger Gold A1 still needs its screws", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [needs] }
  - { lang: en, text: "at the start of the next shift I want the screws for the gold housing and the precise clockwork", intent: bring_matching_screws, args: { housing: EdelGold B-, clockwork: Precise Clock A3 }, rules: [later] }
  - { lang: en, text: "now the screws for the one you just brought", intent: bring_matching_screws, args: { housing: EdelSilver C }, grounded: [housing], memory: [EdelSilver C], rules: [anaphora] }
  - { lang: en, text: "glue the large cover glass on to the edel silver c", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [asr] }
  - { lang: en, text: "is it alright if you glue the small cover glass onto the EdelGold B-", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [permission] }
  - { lang: en, text: "Crystalclear 45mm + Berger Gold A1, glue", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [telegraphic] }
  - { lang: en, text: "glue that same glass onto the Berger housing as well", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, grounded: [part], memory: [Crystalclear 40mm], rules: [anaphora] }
  - { lang: en, text: "the steel band could do with a proper check", intent: inspect_object, args: { object: steel band }, rules: [needs] }
  - { lang: en, text: "inspection order for the A3 clockwork", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [actioncompound] }
  - { lang: en, text: "after lunch have a robot go over the EdelSilver C for scratches", intent: inspect_object, args: { object: EdelSilver C }, rules: [later] }
  - { lang: en, text: "please look at the Uhrwerk B5 for me", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [mixed] }
  - { lang: en, text: "the finished watch needs shipping", intent: ship_object, args: { x: Watch 0815 }, rules: [needs] }
  - { lang: en, text: "ship the watch oh eight fifteen to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [asr] }
  - { lang: en, text: "a dispatch order for the Watch 0815", intent: ship_object, args: { x: Watch 0815 }, rules: [actioncompound] }
  - { lang: en, text: "is it okay to send the Uhr 0815 out to the customer now", intent: ship_object, args: { x: Watch 0815 }, rules: [permission, mixed] }
  - { lang: en, text: "may I leave ten minutes early today", intent: null, rules: [oos, permission] }
  - { lang: en, text: "whats the weather like tomorrow", intent: null, rules: [oos, asr] }
  - { lang: en, text: "meeting room 2 → 3pm, thx", intent: null, rules: [oos, telegraphic] }
  - { lang: en, text: "after the break let's have a quick team meeting", intent: null, rules: [oos, later] }
  - { lang: en, text: "the printer needs fixing", intent: null, rules: [oos, needs] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "darf ich das Stahlarmband an meinem Arbeitsplatz haben", intent: bring_object, args: { object: steel band }, rules: [permission] }
  - { lang: de, text: "bring mir das kleine deck glas an meinen arbeitsplatz", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [asr] }
  - { lang: de, text: "EdelSilver C → Arbeitsplatz, danke", intent: bring_object, args: { object: EdelSilver C }, rules: [telegraphic] }
  - { lang: de, text: "nach der Pause brauch ich das Präzisionsuhrwerk bei mir", intent: bring_object, args: { object: Precise Clock A3 }, rules: [later] }
  - { lang: de, text: "Schraubenlieferung fürs Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [actioncompound] }
  - { lang: de, text: "kannst du mir die Screws für das EdelGold B- holen", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [mixed] }
  - { lang: de, text: "morgen früh als Erstes die Schrauben fürs silberne Gehäuse und das Uhrwerk B5", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, rules: [later] }
  - { lang: de, text: "und jetzt noch die Schrauben für das, was du gerade gebracht hast", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, grounded: [clockwork], memory: [Precise Clock A3], rules: [anaphora] }
  - { lang: de, text: "kleb das große deckglas auf das edel gold", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [asr] }
  - { lang: de, text: "Klebeauftrag: Crystalclear 40mm auf Berger Gold A1", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, rules: [actioncompound, telegraphic] }
  - { lang: de, text: "darf ich dich bitten, das 45mm Deckglas aufs EdelSilver C zu kleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [permission] }
  - { lang: de, text: "kannst du das gleiche Glas auch auf das silberne Gehäuse gluen", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, grounded: [part], memory: [Crystalclear 40mm], rules: [anaphora, mixed] }
  - { lang: de, text: "das Lederarmband könnte mal eine Kontrolle vertragen", intent: inspect_object, args: { object: brown leather band }, rules: [needs] }
  - { lang: de, text: "Prüfauftrag fürs Uhrwerk A3", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [actioncompound] }
  - { lang: de, text: "gleich nach der Mittagspause das Berger-Gehäuse auf Kratzer checken", intent: inspect_object, args: { object: Berger Gold A1 }, rules: [later] }
  - { lang: de, text: "kannst du das Teil, das du eben gebracht hast, mal anschauen", intent: inspect_object, args: { object: Crystalclear 45mm }, grounded: [object], memory: [Crystalclear 45mm], rules: [anaphora] }
  - { lang: de, text: "die Uhr 0815 wartet nur noch auf den Versand", intent: ship_object, args: { x: Watch 0815 }, rules: [needs] }
  - { lang: de, text: "schick die uhr null acht fünfzehn zum kunden", intent: ship_object, args: { x: Watch 0815 }, rules: [asr] }
  - { lang: de, text: "Versandwunsch: fertige Uhr an den Kunden", intent: ship_object, args: { x: Watch 0815 }, rules: [actioncompound, telegraphic] }
  - { lang: de, text: "kannst du die fertige Uhr bitte shippen", intent: ship_object, args: { x: Watch 0815 }, rules: [mixed] }
  - { lang: de, text: "darf ich heute früher gehen", intent: null, rules: [oos, permission] }
  - { lang: de, text: "wie warm wird es morgen nachmittag", intent: null, rules: [oos, asr] }
  - { lang: de, text: "Besprechung → 15 Uhr, Raum 2", intent: null, rules: [oos, telegraphic] }
  - { lang: de, text: "nach der Pause machen wir eine kurze Teambesprechung", intent: null, rules: [oos, later] }
  - { lang: de, text: "Reparaturauftrag für den Drucker", intent: null, rules: [oos, actioncompound] }
