# Overfitting check 4 (helper nlu12b, issue 12): 20 requests per language written before the
# out-of-scope changes of nlu12b and before the engine was run on them, by rules that neither
# paraphrases.yaml nor unseen1..3.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   indirect     an indirect request ("I was wondering whether …", "es wäre gut, wenn …")
#   embedded     the request inside a longer sentence with a subordinate clause ("so that I can …",
#                "damit ich …", "before the shift ends …")
#   colleague    the speaker talks to a colleague about the robot ("Tom, tell the robot to …",
#                "Jana, sag dem Roboter, er soll …")
#   reported     reported speech ("the foreman said you should …", "der Meister meint, …")
#   oos          out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "I was wondering whether the steel band could come over to my table", intent: bring_object, args: { object: steel band }, rules: [indirect] }
  - { lang: en, text: "Tom, tell the robot to bring me the EdelSilver C", intent: bring_object, args: { object: EdelSilver C }, rules: [colleague] }
  - { lang: en, text: "the foreman said you should bring the Precise Clock A3 to me", intent: bring_object, args: { object: Precise Clock A3 }, rules: [reported] }
  - { lang: en, text: "so that I can start the assembly, I need the large cover glass here", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [embedded] }
  - { lang: en, text: "it would help a lot if someone found the screws for the EdelGold B-", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [indirect] }
  - { lang: en, text: "Anna, can you ask the robot for the screws that go with the B5 clockwork", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [colleague] }
  - { lang: en, text: "the planner told me the robot would fetch screws for the Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [reported] }
  - { lang: en, text: "before I close the case I still need the screws for the silver housing", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [embedded] }
  - { lang: en, text: "I was wondering whether the small cover glass could be glued to the EdelGold B-", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [indirect] }
  - { lang: en, text: "Tom, tell the robot to glue the Crystalclear 45mm onto the Berger housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [colleague] }
  - { lang: en, text: "the foreman said the large cover glass has to be glued on the silver housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [reported] }
  - { lang: en, text: "once the housing is clean, the Crystalclear 40mm should be glued onto the Berger Gold A1", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, rules: [embedded] }
  - { lang: en, text: "it would be good if somebody checked the brown leather band", intent: inspect_object, args: { object: brown leather band }, rules: [indirect] }
  - { lang: en, text: "Anna, ask the robot to inspect the EdelSilver C for me", intent: inspect_object, args: { object: EdelSilver C }, rules: [colleague] }
  - { lang: en, text: "quality control said the B5 clockwork needs an inspection", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [reported] }
  - { lang: en, text: "because the last one had scratches, please inspect the gold housing", intent: inspect_object, args: { object: EdelGold B- }, rules: [embedded] }
  - { lang: en, text: "I was wondering whether the finished watch could be shipped today", intent: ship_object, args: { x: Watch 0815 }, rules: [indirect] }
  - { lang: en, text: "Tom, tell the robot to ship the Watch 0815", intent: ship_object, args: { x: Watch 0815 }, rules: [colleague] }
  - { lang: en, text: "the customer called and said they want the finished watch shipped", intent: ship_object, args: { x: Watch 0815 }, rules: [reported] }
  - { lang: en, text: "now that the watch is complete, it can be sent to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [embedded] }
  - { lang: en, text: "I was wondering whether the canteen is open", intent: null, rules: [oos, indirect] }
  - { lang: en, text: "Tom, tell the boss I'll be late", intent: null, rules: [oos, colleague] }
  - { lang: en, text: "the foreman said the meeting is moved to Friday", intent: null, rules: [oos, reported] }
  - { lang: en, text: "it would be nice if the heating worked", intent: null, rules: [oos, indirect] }
  - { lang: en, text: "before I go home I have to call my sister", intent: null, rules: [oos, embedded] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "es wäre gut, wenn das Stahlarmband zu meinem Tisch käme", intent: bring_object, args: { object: steel band }, rules: [indirect] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll mir das EdelSilver C bringen", intent: bring_object, args: { object: EdelSilver C }, rules: [colleague] }
  - { lang: de, text: "der Meister meint, du sollst mir das Precise Clock A3 bringen", intent: bring_object, args: { object: Precise Clock A3 }, rules: [reported] }
  - { lang: de, text: "damit ich mit der Montage anfangen kann, brauche ich das große Deckglas hier", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [embedded] }
  - { lang: de, text: "es würde sehr helfen, wenn jemand die Schrauben für das EdelGold B- suchen würde", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [indirect] }
  - { lang: de, text: "Anna, frag mal den Roboter nach den Schrauben, die zum Uhrwerk B5 gehören", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [colleague] }
  - { lang: de, text: "der Planer hat gesagt, der Roboter holt Schrauben für das Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [reported] }
  - { lang: de, text: "bevor ich das Gehäuse schließe, brauche ich noch die Schrauben für das silberne Gehäuse", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [embedded] }
  - { lang: de, text: "es wäre gut, wenn das kleine Deckglas auf das EdelGold B- geklebt würde", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [indirect] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll das Crystalclear 45mm auf das Berger-Gehäuse kleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [colleague] }
  - { lang: de, text: "der Meister sagt, das große Deckglas muss auf das silberne Gehäuse geklebt werden", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [reported] }
  - { lang: de, text: "sobald das Gehäuse sauber ist, soll das Crystalclear 40mm auf das Berger Gold A1 geklebt werden", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: Berger Gold A1 }, rules: [embedded] }
  - { lang: de, text: "es wäre gut, wenn jemand das braune Lederarmband überprüfen würde", intent: inspect_object, args: { object: brown leather band }, rules: [indirect] }
  - { lang: de, text: "Anna, bitte den Roboter, das EdelSilver C für mich zu inspizieren", intent: inspect_object, args: { object: EdelSilver C }, rules: [colleague] }
  - { lang: de, text: "die Qualitätssicherung hat gesagt, das Uhrwerk B5 braucht eine Inspektion", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [reported] }
  - { lang: de, text: "weil das letzte Kratzer hatte, prüf bitte das goldene Gehäuse", intent: inspect_object, args: { object: EdelGold B- }, rules: [embedded] }
  - { lang: de, text: "es wäre gut, wenn die fertige Uhr heute verschickt werden könnte", intent: ship_object, args: { x: Watch 0815 }, rules: [indirect] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll die Uhr 0815 verschicken", intent: ship_object, args: { x: Watch 0815 }, rules: [colleague] }
  - { lang: de, text: "der Kunde hat angerufen und gesagt, er will die fertige Uhr geschickt bekommen", intent: ship_object, args: { x: Watch 0815 }, rules: [reported] }
  - { lang: de, text: "jetzt, wo die Uhr fertig ist, kann sie an den Kunden gehen", intent: ship_object, args: { x: Watch 0815 }, rules: [embedded] }
  - { lang: de, text: "es wäre gut, wenn die Kantine offen hätte", intent: null, rules: [oos, indirect] }
  - { lang: de, text: "Tom, sag dem Chef, dass ich später komme", intent: null, rules: [oos, colleague] }
  - { lang: de, text: "der Meister sagt, die Besprechung ist auf Freitag verschoben", intent: null, rules: [oos, reported] }
  - { lang: de, text: "es wäre schön, wenn die Heizung funktionieren würde", intent: null, rules: [oos, indirect] }
  - { lang: de, text: "bevor ich heimgehe, muss ich meine Schwester anrufen", intent: null, rules: [oos, embedded] }
