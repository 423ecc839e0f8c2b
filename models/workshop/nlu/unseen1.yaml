# Overfitting check 1 of the virtual workshop (helper nlu12b, issue 12): 20 requests per language
# written before the out-of-scope changes of nlu12b and before the engine was run on them, by rules
# that models/workshop/nlu/paraphrases.yaml does not use. Same format as paraphrases.yaml.
#
# Rules:
#   question     asked as a question about possibility ("is it possible to …", "geht es, dass …")
#   statement    what the robot should do ("you should …", "du solltest …")
#   colleague    the speaker talks to a colleague about the robot ("tell the robot to …")
#   reason       with the reason around it ("I'm building the frame, so …", "weil …")
#   time         urgency or time ("right away", "sofort", "gleich")
#   oos          out of scope: must be turned away
workerLocation: Workbench
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "is it possible to have Ball 6 brought to the workbench", intent: bring_part, args: { part: Ball 6 }, rules: [question] }
  - { lang: en, text: "you should fetch Rectangle 3 for me right away", intent: bring_part, args: { part: Rectangle 3 }, rules: [statement, time] }
  - { lang: en, text: "Tom, tell the robot to get me ball 2", intent: bring_part, args: { part: Ball 2 }, rules: [colleague] }
  - { lang: en, text: "I'm building the frame, so I need rectangle 5 on the bench", intent: bring_part, args: { part: Rectangle 5 }, rules: [reason] }
  - { lang: en, text: "right away, Ball 1 to the workbench", intent: bring_part, args: { part: Ball 1 }, rules: [time] }
  - { lang: en, text: "is it possible to paint Rectangle 4 yellow", intent: paint_part, args: { part: Rectangle 4, colour: yellow }, rules: [question] }
  - { lang: en, text: "you should paint ball 3 red", intent: paint_part, args: { part: Ball 3, colour: red }, rules: [statement] }
  - { lang: en, text: "Tom, tell the robot to paint Ball 5 blue", intent: paint_part, args: { part: Ball 5, colour: blue }, rules: [colleague] }
  - { lang: en, text: "the customer wants green, so paint rectangle 1 green", intent: paint_part, args: { part: Rectangle 1, colour: green }, rules: [reason] }
  - { lang: en, text: "right away, make Ball 6 white", intent: paint_part, args: { part: Ball 6, colour: white }, rules: [time] }
  - { lang: en, text: "is it possible to glue Ball 4 on the left", intent: attach_part, args: { part: Ball 4, direction: left, method: glue }, rules: [question] }
  - { lang: en, text: "you should screw rectangle 2 on the top", intent: attach_part, args: { part: Rectangle 2, direction: top, method: screw }, rules: [statement] }
  - { lang: en, text: "Tom, tell the robot to glue Ball 1 to the right", intent: attach_part, args: { part: Ball 1, direction: right, method: glue }, rules: [colleague] }
  - { lang: en, text: "the base needs feet, so screw Rectangle 6 to the bottom", intent: attach_part, args: { part: Rectangle 6, direction: bottom, method: screw }, rules: [reason] }
  - { lang: en, text: "right now, glue ball 3 on top of the workpiece", intent: attach_part, args: { part: Ball 3, direction: top, method: glue }, rules: [time] }
  - { lang: en, text: "is it possible to ship the workpiece today", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [question, time] }
  - { lang: en, text: "you should send the workpiece to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [statement] }
  - { lang: en, text: "Tom, tell the robot to ship the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [colleague] }
  - { lang: en, text: "the customer is waiting, so ship the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [reason] }
  - { lang: en, text: "right away, the workpiece goes to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [time] }
  - { lang: en, text: "is it possible to leave early today", intent: null, rules: [oos, question] }
  - { lang: en, text: "you should get some rest", intent: null, rules: [oos, statement] }
  - { lang: en, text: "Tom, tell the boss I'm sick", intent: null, rules: [oos, colleague] }
  - { lang: en, text: "it's raining, so I'll take the bus", intent: null, rules: [oos, reason] }
  - { lang: en, text: "right away, turn up the music", intent: null, rules: [oos, time] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "geht es, dass Kugel 6 zur Werkbank gebracht wird", intent: bring_part, args: { part: Ball 6 }, rules: [question] }
  - { lang: de, text: "du solltest mir sofort Rechteck 3 holen", intent: bring_part, args: { part: Rectangle 3 }, rules: [statement, time] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll mir Kugel 2 bringen", intent: bring_part, args: { part: Ball 2 }, rules: [colleague] }
  - { lang: de, text: "ich baue den Rahmen, deshalb brauche ich Rechteck 5 auf der Werkbank", intent: bring_part, args: { part: Rectangle 5 }, rules: [reason] }
  - { lang: de, text: "sofort Kugel 1 zur Werkbank", intent: bring_part, args: { part: Ball 1 }, rules: [time] }
  - { lang: de, text: "geht es, dass Rechteck 4 gelb lackiert wird", intent: paint_part, args: { part: Rectangle 4, colour: yellow }, rules: [question] }
  - { lang: de, text: "du solltest Kugel 3 rot lackieren", intent: paint_part, args: { part: Ball 3, colour: red }, rules: [statement] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll Kugel 5 blau lackieren", intent: paint_part, args: { part: Ball 5, colour: blue }, rules: [colleague] }
  - { lang: de, text: "der Kunde will Grün, also lackiere Rechteck 1 grün", intent: paint_part, args: { part: Rectangle 1, colour: green }, rules: [reason] }
  - { lang: de, text: "gleich Kugel 6 weiß lackieren", intent: paint_part, args: { part: Ball 6, colour: white }, rules: [time] }
  - { lang: de, text: "geht es, dass Kugel 4 links angeklebt wird", intent: attach_part, args: { part: Ball 4, direction: left, method: glue }, rules: [question] }
  - { lang: de, text: "du solltest Rechteck 2 oben anschrauben", intent: attach_part, args: { part: Rectangle 2, direction: top, method: screw }, rules: [statement] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll Kugel 1 rechts ankleben", intent: attach_part, args: { part: Ball 1, direction: right, method: glue }, rules: [colleague] }
  - { lang: de, text: "der Sockel braucht Füße, also schraub Rechteck 6 unten an", intent: attach_part, args: { part: Rectangle 6, direction: bottom, method: screw }, rules: [reason] }
  - { lang: de, text: "sofort Kugel 3 oben auf das Werkstück kleben", intent: attach_part, args: { part: Ball 3, direction: top, method: glue }, rules: [time] }
  - { lang: de, text: "geht es, dass das Werkstück heute verschickt wird", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [question, time] }
  - { lang: de, text: "du solltest das Werkstück an den Kunden schicken", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [statement] }
  - { lang: de, text: "Tom, sag dem Roboter, er soll das Werkstück verschicken", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [colleague] }
  - { lang: de, text: "der Kunde wartet, also verschick das Werkstück", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [reason] }
  - { lang: de, text: "sofort das Werkstück zum Kunden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [time] }
  - { lang: de, text: "geht es, dass ich heute früher gehe", intent: null, rules: [oos, question] }
  - { lang: de, text: "du solltest dich mal ausruhen", intent: null, rules: [oos, statement] }
  - { lang: de, text: "Tom, sag dem Chef, dass ich krank bin", intent: null, rules: [oos, colleague] }
  - { lang: de, text: "es regnet, deshalb nehme ich den Bus", intent: null, rules: [oos, reason] }
  - { lang: de, text: "sofort die Musik lauter machen", intent: null, rules: [oos, time] }
