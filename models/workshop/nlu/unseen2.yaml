# Overfitting check 2 of the virtual workshop (helper nlu12c, issue 12): 20 requests per language
# written before the changes of nlu12c and before the engine was run on them, by rules that neither
# paraphrases.yaml nor unseen1.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   ability      a question about ability, to nobody in particular ("can somebody …", "kann mal jemand …")
#   terse        very short, no article, two to five words ("Kugel 8 grün", "Rectangle 8, here")
#   midcorrect   the worker corrects themselves in mid-sentence; the value after the correction counts
#                ("paint ball 2 red, no, yellow", "lackier das, nein, verschick das Werkstück")
#   nonnative    learner grammar and false friends ("please you give for me …", "bitte du geben mir …")
#   tag          a statement with a tag question ("…, won't you?", "…, oder?", "…, gell?")
#   oos          out of scope: must be turned away
workerLocation: Workbench
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "can somebody bring ball 7 to the bench?", intent: bring_part, args: { part: Ball 7 }, rules: [ability] }
  - { lang: en, text: "Rectangle 8, here", intent: bring_part, args: { part: Rectangle 8 }, rules: [terse] }
  - { lang: en, text: "bring me ball 2, sorry, ball 9", intent: bring_part, args: { part: Ball 9 }, rules: [midcorrect] }
  - { lang: en, text: "please you give for me the block 4", intent: bring_part, args: { part: Rectangle 4 }, rules: [nonnative] }
  - { lang: en, text: "you'll fetch sphere 5 for me, won't you?", intent: bring_part, args: { part: Ball 5 }, rules: [tag] }
  - { lang: en, text: "could anyone paint rectangle 7 blue?", intent: paint_part, args: { part: Rectangle 7, colour: blue }, rules: [ability] }
  - { lang: en, text: "ball 8 green", intent: paint_part, args: { part: Ball 8, colour: green }, rules: [terse] }
  - { lang: en, text: "paint ball 2 red, no, yellow", intent: paint_part, args: { part: Ball 2, colour: yellow }, rules: [midcorrect] }
  - { lang: en, text: "please make the ball 9 in colour white", intent: paint_part, args: { part: Ball 9, colour: white }, rules: [nonnative] }
  - { lang: en, text: "you can paint block 3 black, right?", intent: paint_part, args: { part: Rectangle 3, colour: black }, rules: [tag] }
  - { lang: en, text: "can somebody screw ball 7 onto the right side?", intent: attach_part, args: { part: Ball 7, direction: right, method: screw }, rules: [ability] }
  - { lang: en, text: "rectangle 9, left, glue", intent: attach_part, args: { part: Rectangle 9, direction: left, method: glue }, rules: [terse] }
  - { lang: en, text: "glue ball 8 on the left, I mean on the bottom", intent: attach_part, args: { part: Ball 8, direction: bottom, method: glue }, rules: [midcorrect] }
  - { lang: en, text: "please you fix with screws the rectangle 5 on top", intent: attach_part, args: { part: Rectangle 5, direction: top, method: screw }, rules: [nonnative] }
  - { lang: en, text: "you'll glue sphere 2 underneath, won't you?", intent: attach_part, args: { part: Ball 2, direction: bottom, method: glue }, rules: [tag] }
  - { lang: en, text: "could anyone send the workpiece off?", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [ability] }
  - { lang: en, text: "workpiece, ship it", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [terse] }
  - { lang: en, text: "paint the, no, ship the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [midcorrect] }
  - { lang: en, text: "please you make the sending of the workpiece to customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [nonnative] }
  - { lang: en, text: "the workpiece goes to the customer now, yes?", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [tag] }
  - { lang: en, text: "can somebody turn off the lights", intent: null, rules: [oos, ability] }
  - { lang: en, text: "lunch?", intent: null, rules: [oos, terse] }
  - { lang: en, text: "I start at seven, sorry, at eight tomorrow", intent: null, rules: [oos, midcorrect] }
  - { lang: en, text: "please you say me what time it is", intent: null, rules: [oos, nonnative] }
  - { lang: en, text: "it's hot today, isn't it?", intent: null, rules: [oos, tag] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "kann mal jemand Kugel 7 zur Werkbank bringen?", intent: bring_part, args: { part: Ball 7 }, rules: [ability] }
  - { lang: de, text: "Rechteck 8 her", intent: bring_part, args: { part: Rectangle 8 }, rules: [terse] }
  - { lang: de, text: "hol mir Kugel 2, äh nein, Kugel 9", intent: bring_part, args: { part: Ball 9 }, rules: [midcorrect] }
  - { lang: de, text: "bitte du geben mir Block 4", intent: bring_part, args: { part: Rectangle 4 }, rules: [nonnative] }
  - { lang: de, text: "du holst mir doch Kugel 5, oder?", intent: bring_part, args: { part: Ball 5 }, rules: [tag] }
  - { lang: de, text: "könnte jemand Rechteck 7 blau lackieren?", intent: paint_part, args: { part: Rectangle 7, colour: blue }, rules: [ability] }
  - { lang: de, text: "Kugel 8 grün", intent: paint_part, args: { part: Ball 8, colour: green }, rules: [terse] }
  - { lang: de, text: "lackier Kugel 2 rot, nein, gelb", intent: paint_part, args: { part: Ball 2, colour: yellow }, rules: [midcorrect] }
  - { lang: de, text: "bitte machen Kugel 9 in Farbe weiß", intent: paint_part, args: { part: Ball 9, colour: white }, rules: [nonnative] }
  - { lang: de, text: "du lackierst Quader 3 schwarz, gell?", intent: paint_part, args: { part: Rectangle 3, colour: black }, rules: [tag] }
  - { lang: de, text: "kann jemand Kugel 7 rechts anschrauben?", intent: attach_part, args: { part: Ball 7, direction: right, method: screw }, rules: [ability] }
  - { lang: de, text: "Rechteck 9 links ankleben", intent: attach_part, args: { part: Rectangle 9, direction: left, method: glue }, rules: [terse] }
  - { lang: de, text: "kleb Kugel 8 links an, ich mein unten", intent: attach_part, args: { part: Ball 8, direction: bottom, method: glue }, rules: [midcorrect] }
  - { lang: de, text: "bitte du machen fest mit Schrauben Rechteck 5 oben", intent: attach_part, args: { part: Rectangle 5, direction: top, method: screw }, rules: [nonnative] }
  - { lang: de, text: "du klebst Kugel 2 unten an, ja?", intent: attach_part, args: { part: Ball 2, direction: bottom, method: glue }, rules: [tag] }
  - { lang: de, text: "kann jemand das Werkstück verschicken?", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [ability] }
  - { lang: de, text: "Werkstück versenden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [terse] }
  - { lang: de, text: "lackier das, nein, verschick das Werkstück", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [midcorrect] }
  - { lang: de, text: "bitte du machen Versand von Werkstück zu Kunde", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [nonnative] }
  - { lang: de, text: "das Werkstück geht jetzt raus, oder?", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [tag] }
  - { lang: de, text: "kann mal jemand das Licht ausmachen", intent: null, rules: [oos, ability] }
  - { lang: de, text: "Mittagspause?", intent: null, rules: [oos, terse] }
  - { lang: de, text: "ich fang morgen um sieben an, nein, um acht", intent: null, rules: [oos, midcorrect] }
  - { lang: de, text: "bitte du sagen mir, wie spät ist", intent: null, rules: [oos, nonnative] }
  - { lang: de, text: "heute ist es heiß, oder?", intent: null, rules: [oos, tag] }
