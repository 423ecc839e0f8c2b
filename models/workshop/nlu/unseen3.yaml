# Overfitting check 3 of the virtual workshop (helper nlu12d, issue 12): 20 requests per language
# written before the changes of nlu12d and before the engine was run on them, by rules that neither
# paraphrases.yaml nor unseen1/unseen2.yaml uses (the rules of models/mrk40/nlu/unseen6.yaml).
# Same format as paraphrases.yaml.
#
# Rules:
#   story        the request at the end of a short story of what the worker did or what happened
#   passive      an agentless passive or "is to be" as the whole request ("Ball 7 is to be painted …",
#                "… ist anzuschrauben", "… gehört lackiert")
#   fleet        a condition about the robots, not the part ("if a robot is free …", "falls ein Roboter Zeit hat")
#   onlythis     the other task ruled out next to the request ("no glue, screw …", "nicht lackieren, nur …")
#   jargon       shop-floor jargon and abbreviations ("rect 5", "one coat", "Pos. unten", "spritzen")
#   regional     regional words: British English ("grab us", "will ya"), Austrian and Swiss German
#                ("heast", "gschwind", "Grüezi", "parat", "spedieren")
#   germanenglish English from a German native speaker (verb at the end, "until" for "by", "under side")
#   konjunktiv   German Konjunktiv I and II ("man lackiere …", "bräuchte man …")
#   oos          out of scope: must be turned away
workerLocation: Workbench
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "I've sanded the frame and drilled the holes, now I just need Ball 4 over here", intent: bring_part, args: { part: Ball 4 }, rules: [story] }
  - { lang: en, text: "Rectangle 6 is to be brought to the workbench", intent: bring_part, args: { part: Rectangle 6 }, rules: [passive] }
  - { lang: en, text: "if a robot is free, send Ball 8 to the bench", intent: bring_part, args: { part: Ball 8 }, rules: [fleet] }
  - { lang: en, text: "no painting, just bring Rectangle 2 to me", intent: bring_part, args: { part: Rectangle 2 }, rules: [onlythis] }
  - { lang: en, text: "cheers, grab us ball 3, will ya", intent: bring_part, args: { part: Ball 3 }, rules: [regional] }
  - { lang: en, text: "Ball 7 is to be painted green", intent: paint_part, args: { part: Ball 7, colour: green }, rules: [passive] }
  - { lang: en, text: "Can you the Ball 1 blue paint?", intent: paint_part, args: { part: Ball 1, colour: blue }, rules: [germanenglish] }
  - { lang: en, text: "rect 5, one coat of white", intent: paint_part, args: { part: Rectangle 5, colour: white }, rules: [jargon] }
  - { lang: en, text: "when a robot has a moment, paint Rectangle 8 black", intent: paint_part, args: { part: Rectangle 8, colour: black }, rules: [fleet] }
  - { lang: en, text: "the customer rang and changed his mind again, so Ball 6 has to be red now", intent: paint_part, args: { part: Ball 6, colour: red }, rules: [story] }
  - { lang: en, text: "Ball 9 is to be screwed on at the top", intent: attach_part, args: { part: Ball 9, direction: top, method: screw }, rules: [passive] }
  - { lang: en, text: "no glue, screw Rectangle 1 on the left", intent: attach_part, args: { part: Rectangle 1, direction: left, method: screw }, rules: [onlythis] }
  - { lang: en, text: "if a robot is free, glue ball 2 on the right", intent: attach_part, args: { part: Ball 2, direction: right, method: glue }, rules: [fleet] }
  - { lang: en, text: "Please screw the Rectangle 3 on the under side", intent: attach_part, args: { part: Rectangle 3, direction: bottom, method: screw }, rules: [germanenglish] }
  - { lang: en, text: "rect 7, glue job, bottom side", intent: attach_part, args: { part: Rectangle 7, direction: bottom, method: glue }, rules: [jargon] }
  - { lang: en, text: "the workpiece is to be shipped to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [passive] }
  - { lang: en, text: "I've put the last ball on and checked everything, so the workpiece can go out now", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [story] }
  - { lang: en, text: "if a robot has time, the workpiece goes off to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [fleet] }
  - { lang: en, text: "no more painting, just ship the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [onlythis] }
  - { lang: en, text: "The workpiece is ready, please send it until this evening to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [germanenglish] }
  - { lang: en, text: "I've done half my shift and I'm starving, order me a pizza", intent: null, rules: [oos, story] }
  - { lang: en, text: "the windows are to be cleaned", intent: null, rules: [oos, passive] }
  - { lang: en, text: "if a robot is free, it could sweep the car park", intent: null, rules: [oos, fleet] }
  - { lang: en, text: "not the heater, just switch the fan on", intent: null, rules: [oos, onlythis] }
  - { lang: en, text: "Can you tell me when comes the next bus?", intent: null, rules: [oos, germanenglish] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "ich hab den Rahmen geschliffen und die Löcher gebohrt, jetzt fehlt mir nur noch Kugel 4", intent: bring_part, args: { part: Ball 4 }, rules: [story] }
  - { lang: de, text: "Rechteck 6 muss zur Werkbank gebracht werden", intent: bring_part, args: { part: Rectangle 6 }, rules: [passive] }
  - { lang: de, text: "falls ein Roboter frei ist, Kugel 8 zu mir an die Werkbank", intent: bring_part, args: { part: Ball 8 }, rules: [fleet] }
  - { lang: de, text: "nicht lackieren, nur Rechteck 2 herbringen", intent: bring_part, args: { part: Rectangle 2 }, rules: [onlythis] }
  - { lang: de, text: "heast, gib ma gschwind die Kugel 3", intent: bring_part, args: { part: Ball 3 }, rules: [regional] }
  - { lang: de, text: "Kugel 7 gehört grün lackiert", intent: paint_part, args: { part: Ball 7, colour: green }, rules: [passive, regional] }
  - { lang: de, text: "man lackiere Kugel 1 blau", intent: paint_part, args: { part: Ball 1, colour: blue }, rules: [konjunktiv] }
  - { lang: de, text: "Rechteck 5 einmal weiß spritzen", intent: paint_part, args: { part: Rectangle 5, colour: white }, rules: [jargon] }
  - { lang: de, text: "wenn ein Roboter Zeit hat, Rechteck 8 schwarz lackieren", intent: paint_part, args: { part: Rectangle 8, colour: black }, rules: [fleet] }
  - { lang: de, text: "der Kunde hat angerufen und es sich wieder anders überlegt, Kugel 6 soll jetzt doch rot werden", intent: paint_part, args: { part: Ball 6, colour: red }, rules: [story] }
  - { lang: de, text: "Kugel 9 ist oben anzuschrauben", intent: attach_part, args: { part: Ball 9, direction: top, method: screw }, rules: [passive] }
  - { lang: de, text: "nicht kleben, Rechteck 1 links anschrauben", intent: attach_part, args: { part: Rectangle 1, direction: left, method: screw }, rules: [onlythis] }
  - { lang: de, text: "falls ein Roboter frei ist, Kugel 2 rechts ankleben", intent: attach_part, args: { part: Ball 2, direction: right, method: glue }, rules: [fleet] }
  - { lang: de, text: "Rechteck 3 bräuchte man unten angeschraubt", intent: attach_part, args: { part: Rectangle 3, direction: bottom, method: screw }, rules: [konjunktiv] }
  - { lang: de, text: "Rechteck 7, Pos. unten, kleben", intent: attach_part, args: { part: Rectangle 7, direction: bottom, method: glue }, rules: [jargon] }
  - { lang: de, text: "das Werkstück ist an den Kunden zu versenden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [passive] }
  - { lang: de, text: "ich hab die letzte Kugel dran und alles kontrolliert, das Werkstück kann jetzt raus", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [story] }
  - { lang: de, text: "wenn ein Roboter Zeit hat, geht das Werkstück zum Kunden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [fleet] }
  - { lang: de, text: "kein Lack mehr, das Werkstück einfach verschicken", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [onlythis] }
  - { lang: de, text: "Grüezi, das Werkstück ist parat, bitte an den Kunden spedieren", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [regional] }
  - { lang: de, text: "ich hab die halbe Schicht rum und hab Hunger, bestell mir eine Pizza", intent: null, rules: [oos, story] }
  - { lang: de, text: "die Fenster müssen geputzt werden", intent: null, rules: [oos, passive] }
  - { lang: de, text: "falls ein Roboter frei ist, könnte er den Parkplatz kehren", intent: null, rules: [oos, fleet] }
  - { lang: de, text: "nicht die Heizung, nur den Ventilator anmachen", intent: null, rules: [oos, onlythis] }
  - { lang: de, text: "heast, wann fahrt der nächste Bus?", intent: null, rules: [oos, regional] }
