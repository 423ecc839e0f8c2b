# Overfitting check 2 of helper nlu12 (issue 12): 20 requests per language written before the second
# group of engine changes and before the engine was run on them, by rules neither paraphrases.yaml
# nor unseen1.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   time         an urgency or time ("as soon as possible", "sofort", "heute noch")
#   statement    a statement of what the robot should do ("you should …", "du solltest …")
#   conditional  a condition first ("if the … is free, …", "wenn möglich, …")
#   abbreviation chat abbreviations ("pls", "thx", "asap")
#   correction   the worker corrects themselves ("no wait, I meant …", "nein warte, …")
#   wantpassive  "I'd like the … to be …", "ich hätte gern, dass … wird"
#   dialect      regional German ("bring mer mal")
#   ellipsis     a fragment without a verb
#   nominal      the request as a noun phrase
#   negation     what not to do, then what to do
#   oos          out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "as soon as possible I need the B5 clockwork at my workplace", intent: bring_object, args: { object: Precise Clock B5 }, rules: [time] }
  - { lang: en, text: "you should bring the metal bracelet over to me", intent: bring_object, args: { object: steel band }, rules: [statement] }
  - { lang: en, text: "if the EdelGold B- is free, could a robot bring it to me", intent: bring_object, args: { object: EdelGold B- }, rules: [conditional] }
  - { lang: en, text: "thx, and now the 45mm cover glass pls", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [abbreviation, ellipsis] }
  - { lang: en, text: "no wait, I meant the screws for the EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [correction, ellipsis] }
  - { lang: en, text: "you should fetch the matching screws for the Precise Clock A3 asap", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [statement, abbreviation] }
  - { lang: en, text: "I'd like the screws for the Berger Gold A1 to be brought here", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [wantpassive] }
  - { lang: en, text: "the screws for the B5 clockwork and the silver housing, right now", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, rules: [time, ellipsis] }
  - { lang: en, text: "I'd like the 40mm cover glass to be glued onto the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [wantpassive] }
  - { lang: en, text: "as soon as the adhesive is ready, glue the Crystalclear 45mm to the gold housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [time, conditional] }
  - { lang: en, text: "you should attach the large cover glass to the Berger housing with some adhesive", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [statement] }
  - { lang: en, text: "if possible, bond the small cover glass and the silver housing together", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [conditional] }
  - { lang: en, text: "you should run a check on the steel band", intent: inspect_object, args: { object: steel band }, rules: [statement] }
  - { lang: en, text: "I'd like the Berger Gold A1 to be examined for scratches", intent: inspect_object, args: { object: Berger Gold A1 }, rules: [wantpassive] }
  - { lang: en, text: "no wait, inspect the EdelSilver C first", intent: inspect_object, args: { object: EdelSilver C }, rules: [correction] }
  - { lang: en, text: "a thorough examination of the precise clockwork asap", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [nominal, abbreviation] }
  - { lang: en, text: "if the watch is done, it can go to the customer now", intent: ship_object, args: { x: Watch 0815 }, rules: [conditional] }
  - { lang: en, text: "you should send the finished watch out today", intent: ship_object, args: { x: Watch 0815 }, rules: [statement, time] }
  - { lang: en, text: "I'd like the Watch 0815 to be dispatched right away", intent: ship_object, args: { x: Watch 0815 }, rules: [wantpassive, time] }
  - { lang: en, text: "no wait, don't inspect it, ship the finished watch", intent: ship_object, args: { x: Watch 0815 }, rules: [correction, negation] }
  - { lang: en, text: "how do I clean the coffee machine", intent: null, rules: [oos] }
  - { lang: en, text: "what's for lunch today", intent: null, rules: [oos] }
  - { lang: en, text: "you should take a break", intent: null, rules: [oos] }
  - { lang: en, text: "if it rains, close the windows", intent: null, rules: [oos] }
  - { lang: en, text: "when does the next bus leave", intent: null, rules: [oos] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "so schnell wie möglich brauche ich das Uhrwerk B5 an meinem Arbeitsplatz", intent: bring_object, args: { object: Precise Clock B5 }, rules: [time] }
  - { lang: de, text: "du solltest mir das Metallarmband bringen", intent: bring_object, args: { object: steel band }, rules: [statement] }
  - { lang: de, text: "wenn das EdelGold B- frei ist, bring es mir bitte", intent: bring_object, args: { object: EdelGold B- }, rules: [conditional] }
  - { lang: de, text: "danke, und jetzt noch das große Deckglas", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [ellipsis] }
  - { lang: de, text: "nein warte, ich meinte die Schrauben für das EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [correction, ellipsis] }
  - { lang: de, text: "bring mer mal die Schrauben fürs Uhrwerk A3", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [dialect] }
  - { lang: de, text: "ich hätte gern, dass die Schrauben für das Berger Gold A1 hergebracht werden", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [wantpassive] }
  - { lang: de, text: "Schrauben fürs B5-Uhrwerk und das silberne Gehäuse, und zwar sofort", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, rules: [time, ellipsis] }
  - { lang: de, text: "ich hätte gern, dass das kleine Deckglas auf das EdelSilver C geklebt wird", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [wantpassive] }
  - { lang: de, text: "sobald der Kleber bereit ist, kleb das Crystalclear 45mm aufs goldene Gehäuse", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [time, conditional] }
  - { lang: de, text: "du solltest das große Deckglas mit Klebstoff am Berger-Gehäuse befestigen", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [statement] }
  - { lang: de, text: "wenn möglich, das kleine Deckglas und das silberne Gehäuse miteinander verkleben", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [conditional] }
  - { lang: de, text: "du solltest das Stahlarmband mal durchsehen", intent: inspect_object, args: { object: steel band }, rules: [statement] }
  - { lang: de, text: "ich hätte gern, dass das Berger Gold A1 auf Kratzer untersucht wird", intent: inspect_object, args: { object: Berger Gold A1 }, rules: [wantpassive] }
  - { lang: de, text: "nein warte, zuerst das EdelSilver C begutachten", intent: inspect_object, args: { object: EdelSilver C }, rules: [correction] }
  - { lang: de, text: "eine gründliche Begutachtung des Präzisionsuhrwerks, so schnell wie möglich", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [nominal, time] }
  - { lang: de, text: "wenn die Uhr fertig ist, kann sie jetzt zum Kunden", intent: ship_object, args: { x: Watch 0815 }, rules: [conditional] }
  - { lang: de, text: "du solltest die fertige Uhr heute noch verschicken", intent: ship_object, args: { x: Watch 0815 }, rules: [statement, time] }
  - { lang: de, text: "ich hätte gern, dass die Uhr 0815 sofort versendet wird", intent: ship_object, args: { x: Watch 0815 }, rules: [wantpassive, time] }
  - { lang: de, text: "nein warte, nicht prüfen, die fertige Uhr gleich versenden", intent: ship_object, args: { x: Watch 0815 }, rules: [correction, negation] }
  - { lang: de, text: "wie reinige ich die Kaffeemaschine", intent: null, rules: [oos] }
  - { lang: de, text: "was gibt es heute zum Mittagessen", intent: null, rules: [oos] }
  - { lang: de, text: "du solltest mal Pause machen", intent: null, rules: [oos] }
  - { lang: de, text: "wenn es regnet, mach die Fenster zu", intent: null, rules: [oos] }
  - { lang: de, text: "wann fährt der nächste Bus", intent: null, rules: [oos] }
