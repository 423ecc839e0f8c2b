# Second held-out set of the virtual workshop (issue 12), written by the paraphrase rules listed in
# models/mrk40/nlu/paraphrases.yaml (verb, order, politeness, filler, typo, reference, compound,
# separable, oos), none of which the task files' training sentences use. Never read by the corpus
# generator; a test checks that no sentence shape of this file occurs in the training corpus.
# `args` are the task arguments after the dialogue's grounding; `grounded` lists those that come from
# the discourse memory (`memory`, most recent first) or from what is at the worker's location.
workerLocation: Workbench
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "carry Ball 3 over to the workbench", intent: bring_part, args: { part: Ball 3 }, rules: [verb] }
  - { lang: en, text: "could you kindly get me rectangle 4", intent: bring_part, args: { part: Rectangle 4 }, rules: [politeness] }
  - { lang: en, text: "ball 5, I need it at the bench", intent: bring_part, args: { part: Ball 5 }, rules: [order] }
  - { lang: en, text: "um get me uh block 2", intent: bring_part, args: { part: Rectangle 2 }, rules: [filler] }
  - { lang: en, text: "bring me the Rectnagle 5", intent: bring_part, args: { part: Rectangle 5 }, rules: [typo] }
  - { lang: en, text: "I'd love to have Ball 4 here on the bench", intent: bring_part, args: { part: Ball 4 }, rules: [verb] }
  - { lang: en, text: "move the black ball 1 over to the workbench", intent: bring_part, args: { part: Ball 1 }, rules: [verb] }
  - { lang: en, text: "hand over rectangle 6 please", intent: bring_part, args: { part: Rectangle 6 }, rules: [verb] }
  - { lang: en, text: "spray paint Ball 2 green", intent: paint_part, args: { part: Ball 2, colour: green }, rules: [verb] }
  - { lang: en, text: "I'd like Rectangle 3 to be blue", intent: paint_part, args: { part: Rectangle 3, colour: blue }, rules: [order] }
  - { lang: en, text: "could you please give Ball 4 a coat of white", intent: paint_part, args: { part: Ball 4, colour: white }, rules: [politeness] }
  - { lang: en, text: "uh paint, um, block 5 red", intent: paint_part, args: { part: Rectangle 5, colour: red }, rules: [filler] }
  - { lang: en, text: "pait the Ball 6 yelow", intent: paint_part, args: { part: Ball 6, colour: yellow }, rules: [typo] }
  - { lang: en, text: "turn Rectangle 2 red", intent: paint_part, args: { part: Rectangle 2, colour: red }, rules: [verb] }
  - { lang: en, text: "colour it blue", intent: paint_part, args: { part: Ball 3, colour: blue }, grounded: [part], memory: [Ball 3], rules: [reference] }
  - { lang: en, text: "the ball 1 should be black again", intent: paint_part, args: { part: Ball 1, colour: black }, rules: [order] }
  - { lang: en, text: "dye rectangle 6 green", intent: paint_part, args: { part: Rectangle 6, colour: green }, rules: [verb] }
  - { lang: en, text: "paint this ball white", intent: paint_part, args: { part: Ball 2, colour: white }, grounded: [part], memory: [Ball 2], rules: [reference] }
  - { lang: en, text: "red paint on Ball 5, please", intent: paint_part, args: { part: Ball 5, colour: red }, rules: [order] }
  - { lang: en, text: "stick Ball 2 on the left with glue", intent: attach_part, args: { part: Ball 2, direction: left, method: glue }, rules: [verb] }
  - { lang: en, text: "screw rectangle 3 onto the top", intent: attach_part, args: { part: Rectangle 3, direction: top, method: screw }, rules: [order] }
  - { lang: en, text: "on the right side, glue Ball 4", intent: attach_part, args: { part: Ball 4, direction: right, method: glue }, rules: [order] }
  - { lang: en, text: "would you mind screwing block 1 to the bottom", intent: attach_part, args: { part: Rectangle 1, direction: bottom, method: screw }, rules: [politeness] }
  - { lang: en, text: "uh glue the ball 5 to the um left", intent: attach_part, args: { part: Ball 5, direction: left, method: glue }, rules: [filler] }
  - { lang: en, text: "atach Rectangle 4 at the bottom using glue", intent: attach_part, args: { part: Rectangle 4, direction: bottom, method: glue }, rules: [typo] }
  - { lang: en, text: "glue it on top", intent: attach_part, args: { part: Ball 6, direction: top, method: glue }, grounded: [part], memory: [Ball 6], rules: [reference] }
  - { lang: en, text: "fasten Ball 3 on the right with screws", intent: attach_part, args: { part: Ball 3, direction: right, method: screw }, rules: [verb] }
  - { lang: en, text: "put rectangle 2 below the last part and glue it", intent: attach_part, args: { part: Rectangle 2, direction: bottom, method: glue }, rules: [verb] }
  - { lang: en, text: "Ball 1 goes on the left, screw it", intent: attach_part, args: { part: Ball 1, direction: left, method: screw }, rules: [order] }
  - { lang: en, text: "mount the rectangle 6 above, glued", intent: attach_part, args: { part: Rectangle 6, direction: top, method: glue }, rules: [verb] }
  - { lang: en, text: "please screw on the Ball 2 to the right", intent: attach_part, args: { part: Ball 2, direction: right, method: screw }, rules: [verb] }
  - { lang: en, text: "the workpiece is done, off to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [order] }
  - { lang: en, text: "could you please send my workpiece out", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [politeness] }
  - { lang: en, text: "shipp the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [typo] }
  - { lang: en, text: "mail the product to the client", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [verb] }
  - { lang: en, text: "we're finished, ship it", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, grounded: [workpiece], memory: [], rules: [reference] }
  - { lang: en, text: "ok ok send it away to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, grounded: [workpiece], memory: [], rules: [reference, filler] }
  - { lang: en, text: "forward this workpiece to shipping", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [verb] }
  # out of scope
  - { lang: en, text: "what time is it", intent: null, rules: [oos] }
  - { lang: en, text: "say something funny", intent: null, rules: [oos] }
  - { lang: en, text: "turn off the radio", intent: null, rules: [oos] }
  - { lang: en, text: "is it cold outside", intent: null, rules: [oos] }
  - { lang: en, text: "call the foreman", intent: null, rules: [oos] }
  - { lang: en, text: "I need a coffee break", intent: null, rules: [oos] }
  - { lang: en, text: "thank you very much", intent: null, rules: [oos] }
  - { lang: en, text: "who is on the late shift today", intent: null, rules: [oos] }
  - { lang: en, text: "order new gloves for me", intent: null, rules: [oos] }
  - { lang: en, text: "wake me up at six tomorrow", intent: null, rules: [oos] }
  - { lang: en, text: "open the garage door", intent: null, rules: [oos] }
  - { lang: en, text: "how far is it to Munich", intent: null, rules: [oos] }
  - { lang: en, text: "play my favourite song", intent: null, rules: [oos] }
  - { lang: en, text: "good night", intent: null, rules: [oos] }
  - { lang: en, text: "how do you spell workbench", intent: null, rules: [oos] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "schaff Kugel 3 rüber zur Werkbank", intent: bring_part, args: { part: Ball 3 }, rules: [verb] }
  - { lang: de, text: "könnten Sie mir bitte das Rechteck 4 holen", intent: bring_part, args: { part: Rectangle 4 }, rules: [politeness] }
  - { lang: de, text: "Kugel 5 brauch ich auf der Werkbank", intent: bring_part, args: { part: Ball 5 }, rules: [order] }
  - { lang: de, text: "ähm hol mir mal äh Rechteck 2", intent: bring_part, args: { part: Rectangle 2 }, rules: [filler] }
  - { lang: de, text: "brign mir Kugel 4", intent: bring_part, args: { part: Ball 4 }, rules: [typo] }
  - { lang: de, text: "hol das Rechteck 6 her", intent: bring_part, args: { part: Rectangle 6 }, rules: [separable] }
  - { lang: de, text: "die schwarze Kugel 1 bitte zur Werkbank", intent: bring_part, args: { part: Ball 1 }, rules: [order] }
  - { lang: de, text: "reich mir mal die Kugel 2 rüber", intent: bring_part, args: { part: Ball 2 }, rules: [verb, separable] }
  - { lang: de, text: "male das Rechteck 1 rot an", intent: paint_part, args: { part: Rectangle 1, colour: red }, rules: [separable] }
  - { lang: de, text: "lackier mir das Rechteck 1 grün", intent: paint_part, args: { part: Rectangle 1, colour: green }, rules: [verb] }
  - { lang: de, text: "Kugel 2 hätte ich gern in Blau", intent: paint_part, args: { part: Ball 2, colour: blue }, rules: [order] }
  - { lang: de, text: "könnten Sie die Kugel 4 bitte weiß lackieren", intent: paint_part, args: { part: Ball 4, colour: white }, rules: [politeness] }
  - { lang: de, text: "äh streich mal Rechteck 5 rot", intent: paint_part, args: { part: Rectangle 5, colour: red }, rules: [filler] }
  - { lang: de, text: "lakiere Kugel 6 gelb", intent: paint_part, args: { part: Ball 6, colour: yellow }, rules: [typo] }
  - { lang: de, text: "färb es blau", intent: paint_part, args: { part: Ball 3, colour: blue }, grounded: [part], memory: [Ball 3], rules: [reference] }
  - { lang: de, text: "mal diese Kugel weiß an", intent: paint_part, args: { part: Ball 2, colour: white }, grounded: [part], memory: [Ball 2], rules: [reference, separable] }
  - { lang: de, text: "Rechteck 6 soll grün lackiert werden", intent: paint_part, args: { part: Rectangle 6, colour: green }, rules: [order] }
  - { lang: de, text: "bemale Rechteck 2 mit roter Farbe", intent: paint_part, args: { part: Rectangle 2, colour: red }, rules: [verb] }
  - { lang: de, text: "die Kugel 1 bitte wieder schwarz anmalen", intent: paint_part, args: { part: Ball 1, colour: black }, rules: [separable, order] }
  - { lang: de, text: "befestige Kugel 2 links", intent: attach_part, args: { part: Ball 2, direction: left }, rules: [verb] }
  - { lang: de, text: "kleb die Kugel 4 rechts an", intent: attach_part, args: { part: Ball 4, direction: right, method: glue }, rules: [separable] }
  - { lang: de, text: "schraub Rechteck 3 oben an", intent: attach_part, args: { part: Rectangle 3, direction: top, method: screw }, rules: [separable] }
  - { lang: de, text: "links bitte die Kugel 5 ankleben", intent: attach_part, args: { part: Ball 5, direction: left, method: glue }, rules: [order, separable] }
  - { lang: de, text: "könnten Sie Rechteck 1 unten anschrauben", intent: attach_part, args: { part: Rectangle 1, direction: bottom, method: screw }, rules: [politeness, separable] }
  - { lang: de, text: "ähm klebe Kugel 3 äh rechts dran", intent: attach_part, args: { part: Ball 3, direction: right, method: glue }, rules: [filler] }
  - { lang: de, text: "befestihe Rechteck 4 unten mit Kleber", intent: attach_part, args: { part: Rectangle 4, direction: bottom, method: glue }, rules: [typo] }
  - { lang: de, text: "kleb es oben an", intent: attach_part, args: { part: Ball 6, direction: top, method: glue }, grounded: [part], memory: [Ball 6], rules: [reference, separable] }
  - { lang: de, text: "Rechteck 2 kommt nach unten, bitte verschrauben", intent: attach_part, args: { part: Rectangle 2, direction: bottom, method: screw }, rules: [order] }
  - { lang: de, text: "schraube die Kugel 1 links fest", intent: attach_part, args: { part: Ball 1, direction: left, method: screw }, rules: [separable] }
  - { lang: de, text: "bring Rechteck 6 oben mit Klebstoff an", intent: attach_part, args: { part: Rectangle 6, direction: top, method: glue }, rules: [separable, verb] }
  - { lang: de, text: "Kugel 2 rechts anschrauben", intent: attach_part, args: { part: Ball 2, direction: right, method: screw }, rules: [separable, order] }
  - { lang: de, text: "das Werkstück ist fertig, ab zum Kunden damit", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [order] }
  - { lang: de, text: "würden Sie bitte mein Werkstück verschicken", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [politeness] }
  - { lang: de, text: "verschike das Werkstück", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [typo] }
  - { lang: de, text: "schick es ab", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, grounded: [workpiece], memory: [], rules: [reference, separable] }
  - { lang: de, text: "das fertige Werkstück an den Kunden senden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [verb, order] }
  - { lang: de, text: "sende das Werkstück bitte an den Auftraggeber", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [verb] }
  # außerhalb des Auftrags
  - { lang: de, text: "wie spät ist es", intent: null, rules: [oos] }
  - { lang: de, text: "erzähl was Lustiges", intent: null, rules: [oos] }
  - { lang: de, text: "mach das Radio aus", intent: null, rules: [oos] }
  - { lang: de, text: "ist es draußen kalt", intent: null, rules: [oos] }
  - { lang: de, text: "ruf den Meister an", intent: null, rules: [oos] }
  - { lang: de, text: "ich brauche eine Kaffeepause", intent: null, rules: [oos] }
  - { lang: de, text: "vielen Dank", intent: null, rules: [oos] }
  - { lang: de, text: "wer hat heute Spätschicht", intent: null, rules: [oos] }
  - { lang: de, text: "bestell mir neue Handschuhe", intent: null, rules: [oos] }
  - { lang: de, text: "weck mich morgen um sechs", intent: null, rules: [oos] }
  - { lang: de, text: "öffne das Garagentor", intent: null, rules: [oos] }
  - { lang: de, text: "wie weit ist es bis München", intent: null, rules: [oos] }
  - { lang: de, text: "spiel mein Lieblingslied", intent: null, rules: [oos] }
  - { lang: de, text: "gute Nacht", intent: null, rules: [oos] }
  - { lang: de, text: "wie schreibt man Werkbank", intent: null, rules: [oos] }
