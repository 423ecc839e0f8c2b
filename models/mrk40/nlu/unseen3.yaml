# Overfitting check 3 of helper nlu12 (issue 12): 20 requests per language written after the idiom
# and particle changes, before the engine was run on them, by rules that neither paraphrases.yaml nor
# unseen1/unseen2.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   preamble     an address or opener first ("hello robot, listen, …", "hallo Roboter, hör mal, …")
#   whquestion   a who-question ("who can bring me …", "wer kann mir …")
#   thirdperson  about the robot in the third person ("the robot should …", "der Roboter soll …")
#   hedge        hesitant ("I think maybe …", "ich glaube, …")
#   we           the team's need ("we need to …", "wir müssen …")
#   repair       a spoken restart ("bring me the, uh, the …")
#   emphasis     stress ("really urgent", "unbedingt", "!")
#   oos          out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "hello robot, listen, I need the Precise Clock B5 over here", intent: bring_object, args: { object: Precise Clock B5 }, rules: [preamble] }
  - { lang: en, text: "who can bring me the brown leather band?", intent: bring_object, args: { object: brown leather band }, rules: [whquestion] }
  - { lang: en, text: "the robot should drop the EdelSilver C at my workplace", intent: bring_object, args: { object: EdelSilver C }, rules: [thirdperson] }
  - { lang: en, text: "I think maybe I could use the small cover glass now", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [hedge] }
  - { lang: en, text: "we need to get the right screws for the EdelGold B-", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [we] }
  - { lang: en, text: "who can find screws that fit the B5 clockwork?", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [whquestion] }
  - { lang: en, text: "hello robot, screws for the silver housing and the A3 clockwork, really urgent", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock A3 }, rules: [preamble, emphasis] }
  - { lang: en, text: "bring me the, uh, the screws, the ones for the Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [repair] }
  - { lang: en, text: "the robot should glue the small cover glass onto the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [thirdperson] }
  - { lang: en, text: "we need to bond the 45mm cover glass with the gold housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [we] }
  - { lang: en, text: "I think maybe the Crystalclear 40mm should get glued to the silver housing", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [hedge] }
  - { lang: en, text: "stick the, um, the large cover glass onto the Berger Gold A1, really firmly", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [repair, emphasis] }
  - { lang: en, text: "who can take a look at the steel band for damage?", intent: inspect_object, args: { object: steel band }, rules: [whquestion] }
  - { lang: en, text: "the robot should scrutinize the EdelGold B- closely", intent: inspect_object, args: { object: EdelGold B- }, rules: [thirdperson] }
  - { lang: en, text: "I think maybe the Precise Clock A3 is damaged, can someone verify that", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [hedge] }
  - { lang: en, text: "hello robot, listen, check the 40mm cover glass for cracks", intent: inspect_object, args: { object: Crystalclear 40mm }, rules: [preamble] }
  - { lang: en, text: "we need to get the finished watch to the customer today", intent: ship_object, args: { x: Watch 0815 }, rules: [we] }
  - { lang: en, text: "who can take care of shipping the Watch 0815?", intent: ship_object, args: { x: Watch 0815 }, rules: [whquestion] }
  - { lang: en, text: "the robot should send the finished watch off to the client", intent: ship_object, args: { x: Watch 0815 }, rules: [thirdperson] }
  - { lang: en, text: "I really want the finished watch out to the customer now!", intent: ship_object, args: { x: Watch 0815 }, rules: [emphasis] }
  - { lang: en, text: "who can help me with my timesheet", intent: null, rules: [oos] }
  - { lang: en, text: "hello robot, how are you", intent: null, rules: [oos] }
  - { lang: en, text: "we need more coffee in the kitchen", intent: null, rules: [oos] }
  - { lang: en, text: "the robot should dance", intent: null, rules: [oos] }
  - { lang: en, text: "I think maybe it's going to snow", intent: null, rules: [oos] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "hallo Roboter, hör mal, ich brauche das Uhrwerk B5 hier", intent: bring_object, args: { object: Precise Clock B5 }, rules: [preamble] }
  - { lang: de, text: "wer kann mir das braune Lederarmband bringen?", intent: bring_object, args: { object: brown leather band }, rules: [whquestion] }
  - { lang: de, text: "der Roboter soll das EdelSilver C an meinem Arbeitsplatz abstellen", intent: bring_object, args: { object: EdelSilver C }, rules: [thirdperson] }
  - { lang: de, text: "ich glaube, ich könnte jetzt das kleine Deckglas gebrauchen", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [hedge] }
  - { lang: de, text: "wir müssen die richtigen Schrauben für das EdelGold B- besorgen", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [we] }
  - { lang: de, text: "wer findet Schrauben, die zum Uhrwerk B5 passen?", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [whquestion] }
  - { lang: de, text: "hallo Roboter, Schrauben fürs silberne Gehäuse und das Uhrwerk A3, echt dringend", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock A3 }, rules: [preamble, emphasis] }
  - { lang: de, text: "bring mir die, äh, die Schrauben, die fürs Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [repair] }
  - { lang: de, text: "der Roboter soll das kleine Deckglas auf das EdelSilver C kleben", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [thirdperson] }
  - { lang: de, text: "wir müssen das 45mm Deckglas mit dem goldenen Gehäuse verbinden", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [we] }
  - { lang: de, text: "ich glaube, das Crystalclear 40mm sollte auf das silberne Gehäuse geklebt werden", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [hedge] }
  - { lang: de, text: "kleb das, ähm, das große Deckglas auf das Berger Gold A1, aber richtig fest", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [repair, emphasis] }
  - { lang: de, text: "wer kann sich das Stahlarmband auf Schäden ansehen?", intent: inspect_object, args: { object: steel band }, rules: [whquestion] }
  - { lang: de, text: "der Roboter soll das EdelGold B- genau untersuchen", intent: inspect_object, args: { object: EdelGold B- }, rules: [thirdperson] }
  - { lang: de, text: "ich glaube, das Precise Clock A3 ist beschädigt, kann das jemand überprüfen", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [hedge] }
  - { lang: de, text: "hallo Roboter, hör mal, prüf das 40mm Deckglas auf Risse", intent: inspect_object, args: { object: Crystalclear 40mm }, rules: [preamble] }
  - { lang: de, text: "wir müssen die fertige Uhr heute noch zum Kunden bringen", intent: ship_object, args: { x: Watch 0815 }, rules: [we] }
  - { lang: de, text: "wer kümmert sich um den Versand der Uhr 0815?", intent: ship_object, args: { x: Watch 0815 }, rules: [whquestion] }
  - { lang: de, text: "der Roboter soll die fertige Uhr an den Kunden schicken", intent: ship_object, args: { x: Watch 0815 }, rules: [thirdperson] }
  - { lang: de, text: "ich will die fertige Uhr jetzt unbedingt beim Kunden haben!", intent: ship_object, args: { x: Watch 0815 }, rules: [emphasis] }
  - { lang: de, text: "wer kann mir bei meinem Stundenzettel helfen", intent: null, rules: [oos] }
  - { lang: de, text: "hallo Roboter, wie geht's dir", intent: null, rules: [oos] }
  - { lang: de, text: "wir brauchen mehr Kaffee in der Küche", intent: null, rules: [oos] }
  - { lang: de, text: "der Roboter soll tanzen", intent: null, rules: [oos] }
  - { lang: de, text: "ich glaube, es schneit bald", intent: null, rules: [oos] }
