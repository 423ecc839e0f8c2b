# Overfitting check 4 of the virtual workshop (helper nlu12e, issue 12): 20 requests per language
# written before the changes of nlu12e and before the engine was run on them, by rules that neither
# paraphrases.yaml nor unseen1..3.yaml uses (the rules of models/mrk40/nlu/unseen7.yaml).
# Same format as paraphrases.yaml.
#
# Rules:
#   asr            speech-recogniser output: lower case, no punctuation, a homophone ("to" for "two"),
#                  a dropped short word, a word split in two ("work bench", "werk stück"), numbers as words
#   telegraphic    a note in shop-floor shorthand with symbols ("Ball 2 → bench", "Rechteck 2 → oben, kleben")
#   permission     asked as permission ("may I have …", "is it ok if …", "darf ich dich bitten …")
#   needs          what the part still needs ("needs painting", "bräuchte einen Anstrich",
#                  "fehlt nur noch der Versand")
#   later          a time in the future ("after the break", "at the end of the shift", "nach dem Mittag")
#   actioncompound a compound noun naming the action ("paint job", "shipping order", "Lackierauftrag",
#                  "Schraubauftrag", "Versandauftrag")
#   anaphora       the part named by what happened to it ("the one you just painted", "das Teil von
#                  eben"); the discourse memory holds it
#   mixed          words of the other language in the sentence ("the Werkstück", "painten", "shippen")
#   oos            out of scope: must be turned away
workerLocation: Workbench
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "may I have Ball 6 over here", intent: bring_part, args: { part: Ball 6 }, rules: [permission] }
  - { lang: en, text: "bring block seven to the work bench", intent: bring_part, args: { part: Rectangle 7 }, rules: [asr] }
  - { lang: en, text: "Ball 2 → bench", intent: bring_part, args: { part: Ball 2 }, rules: [telegraphic] }
  - { lang: en, text: "after the break I'll need Rectangle 9 at the bench", intent: bring_part, args: { part: Rectangle 9 }, rules: [later] }
  - { lang: en, text: "bring me the one you just painted", intent: bring_part, args: { part: Ball 5 }, grounded: [part], memory: [Ball 5], rules: [anaphora] }
  - { lang: en, text: "paint job: Rectangle 4 in yellow", intent: paint_part, args: { part: Rectangle 4, colour: yellow }, rules: [actioncompound] }
  - { lang: en, text: "Ball 3 needs painting green", intent: paint_part, args: { part: Ball 3, colour: green }, rules: [needs] }
  - { lang: en, text: "is it ok if you paint Rectangle 1 white", intent: paint_part, args: { part: Rectangle 1, colour: white }, rules: [permission] }
  - { lang: en, text: "paint ball to blue", intent: paint_part, args: { part: Ball 2, colour: blue }, rules: [asr] }
  - { lang: en, text: "paint the same one black now", intent: paint_part, args: { part: Rectangle 6, colour: black }, grounded: [part], memory: [Rectangle 6], rules: [anaphora] }
  - { lang: en, text: "screw-on job for Ball 5, left side", intent: attach_part, args: { part: Ball 5, direction: left, method: screw }, rules: [actioncompound] }
  - { lang: en, text: "Rectangle 2 → top, glue", intent: attach_part, args: { part: Rectangle 2, direction: top, method: glue }, rules: [telegraphic] }
  - { lang: en, text: "after lunch glue Ball 9 on the right", intent: attach_part, args: { part: Ball 9, direction: right, method: glue }, rules: [later] }
  - { lang: en, text: "can I ask you to screw sphere 4 underneath", intent: attach_part, args: { part: Ball 4, direction: bottom, method: screw }, rules: [permission] }
  - { lang: en, text: "glue the one you just brought on the left", intent: attach_part, args: { part: Rectangle 3, direction: left, method: glue }, grounded: [part], memory: [Rectangle 3], rules: [anaphora] }
  - { lang: en, text: "the workpiece needs shipping to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [needs] }
  - { lang: en, text: "shipping order for the workpiece", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [actioncompound] }
  - { lang: en, text: "ship the work piece to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [asr] }
  - { lang: en, text: "is it alright to send the product off now", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [permission] }
  - { lang: en, text: "at the end of the shift send the Werkstück to the customer", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [later, mixed] }
  - { lang: en, text: "may I open the window", intent: null, rules: [oos, permission] }
  - { lang: en, text: "whats the time in new york", intent: null, rules: [oos, asr] }
  - { lang: en, text: "pizza → canteen, 12:30", intent: null, rules: [oos, telegraphic] }
  - { lang: en, text: "after the break we'll tidy up the tool shelf", intent: null, rules: [oos, later] }
  - { lang: en, text: "the forklift needs charging", intent: null, rules: [oos, needs] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "darf ich Kugel 6 hier auf der Werkbank haben", intent: bring_part, args: { part: Ball 6 }, rules: [permission] }
  - { lang: de, text: "bring mir quader sieben an die werkbank", intent: bring_part, args: { part: Rectangle 7 }, rules: [asr] }
  - { lang: de, text: "Kugel 2 → Werkbank", intent: bring_part, args: { part: Ball 2 }, rules: [telegraphic] }
  - { lang: de, text: "nach der Pause brauch ich Rechteck 9 an der Werkbank", intent: bring_part, args: { part: Rectangle 9 }, rules: [later] }
  - { lang: de, text: "bring mir die, die du eben lackiert hast", intent: bring_part, args: { part: Ball 5 }, grounded: [part], memory: [Ball 5], rules: [anaphora] }
  - { lang: de, text: "Lackierauftrag: Rechteck 4 gelb", intent: paint_part, args: { part: Rectangle 4, colour: yellow }, rules: [actioncompound] }
  - { lang: de, text: "Kugel 3 bräuchte einen grünen Anstrich", intent: paint_part, args: { part: Ball 3, colour: green }, rules: [needs] }
  - { lang: de, text: "kannst du Rechteck 1 weiß painten", intent: paint_part, args: { part: Rectangle 1, colour: white }, rules: [mixed] }
  - { lang: de, text: "lackier kugel zwei blau", intent: paint_part, args: { part: Ball 2, colour: blue }, rules: [asr] }
  - { lang: de, text: "lackier das Teil von eben jetzt schwarz", intent: paint_part, args: { part: Rectangle 6, colour: black }, grounded: [part], memory: [Rectangle 6], rules: [anaphora] }
  - { lang: de, text: "Schraubauftrag für Kugel 5, linke Seite", intent: attach_part, args: { part: Ball 5, direction: left, method: screw }, rules: [actioncompound] }
  - { lang: de, text: "Rechteck 2 → oben, kleben", intent: attach_part, args: { part: Rectangle 2, direction: top, method: glue }, rules: [telegraphic] }
  - { lang: de, text: "nach dem Mittag Kugel 9 rechts ankleben", intent: attach_part, args: { part: Ball 9, direction: right, method: glue }, rules: [later] }
  - { lang: de, text: "darf ich dich bitten, Kugel 4 unten anzuschrauben", intent: attach_part, args: { part: Ball 4, direction: bottom, method: screw }, rules: [permission] }
  - { lang: de, text: "kleb das Teil, das du gerade gebracht hast, links an", intent: attach_part, args: { part: Rectangle 3, direction: left, method: glue }, grounded: [part], memory: [Rectangle 3], rules: [anaphora] }
  - { lang: de, text: "fürs Werkstück fehlt nur noch der Versand", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [needs] }
  - { lang: de, text: "Versandauftrag fürs Werkstück", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [actioncompound] }
  - { lang: de, text: "versende das werk stück an den kunden", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [asr] }
  - { lang: de, text: "darf das Werkstück jetzt zum Kunden raus", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [permission] }
  - { lang: de, text: "kannst du das Werkstück am Schichtende shippen", intent: ship_workpiece, args: { workpiece: Workpiece 1 }, rules: [later, mixed] }
  - { lang: de, text: "darf ich das Fenster aufmachen", intent: null, rules: [oos, permission] }
  - { lang: de, text: "wie spät ist es in new york", intent: null, rules: [oos, asr] }
  - { lang: de, text: "Pizza → Kantine, 12:30", intent: null, rules: [oos, telegraphic] }
  - { lang: de, text: "nach der Pause räumen wir das Werkzeugregal auf", intent: null, rules: [oos, later] }
  - { lang: de, text: "Ladeauftrag für den Gabelstapler", intent: null, rules: [oos, actioncompound] }
