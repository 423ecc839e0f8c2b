# Second held-out set (issue 12): requests as people say them, written by paraphrase rules that no
# training sentence of the task files uses. Never read by the corpus generator; a test checks that
# no sentence shape of this file (entities replaced by placeholders) occurs in the training corpus.
#
# Rules (each utterance names the ones it follows):
#   verb        a verb or idiom no training sentence of the task uses ("carry over", "leimen")
#   order       the object or the goal first, the request after it
#   politeness  "would you be so kind", "wären Sie so nett"
#   filler      "um", "uh", "okay so", "ähm", "mal eben"
#   typo        one slip of the keyboard or the recogniser in a name or a verb
#   reference   the object is not named: "it", "this housing", "my current workpiece"
#   compound    German compounds and contractions ("Goldgehäuse", "fürs", "aufs")
#   separable   German separable verbs, split or joined ("bring … her", "ankleben")
#   oos         out of scope: nothing the scenario can do; must be turned away
#
# `args` are the task arguments the request gives, after the dialogue's grounding; `grounded` lists
# the parameters that come from the discourse memory (`memory`, most recent first) or from what is
# at the worker's location (`workerLocation`), not from a name in the sentence.
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "could you carry the EdelGold B- over to me", intent: bring_object, args: { object: EdelGold B- }, rules: [verb] }
  - { lang: en, text: "I'd appreciate it if you could drop off the silver housing", intent: bring_object, args: { object: EdelSilver C }, rules: [politeness, verb] }
  - { lang: en, text: "the Precise Clock B5, bring it to me please", intent: bring_object, args: { object: Precise Clock B5 }, rules: [order] }
  - { lang: en, text: "um, so, I need uh the steel band", intent: bring_object, args: { object: steel band }, rules: [filler] }
  - { lang: en, text: "bring me the EdelGlod B-", intent: bring_object, args: { object: EdelGold B- }, rules: [typo] }
  - { lang: en, text: "plz fetch me the precise clockwork", intent: bring_object, args: { object: Precise Clock A3 }, rules: [typo] }
  - { lang: en, text: "would you be so kind as to get the Crystalclear 40mm for me", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [politeness] }
  - { lang: en, text: "I'm gonna need the Berger Gold A1 over here", intent: bring_object, args: { object: Berger Gold A1 }, rules: [verb] }
  - { lang: en, text: "over here with the metal bracelet, please", intent: bring_object, args: { object: steel band }, rules: [order] }
  - { lang: en, text: "okay, next I need the M1 screws", intent: bring_object, args: { object: Screw M1.0x4 }, rules: [filler] }
  - { lang: en, text: "can somebody bring the B5 clockwork to my workplace", intent: bring_object, args: { object: Precise Clock B5 }, rules: [verb] }
  - { lang: en, text: "i nead the gold housing", intent: bring_object, args: { object: EdelGold B- }, rules: [typo] }
  - { lang: en, text: "pick up the Crystalclear 45mm from storage and bring it here", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [verb] }
  - { lang: en, text: "EdelSilver C to my desk please", intent: bring_object, args: { object: EdelSilver C }, rules: [order] }
  - { lang: en, text: "bring it to me", intent: bring_object, args: { object: Precise Clock A3 }, grounded: [object], memory: [Precise Clock A3], rules: [reference] }
  - { lang: en, text: "hey, would you mind bringing me the brown band", intent: bring_object, args: { object: brown leather band }, rules: [politeness] }
  - { lang: en, text: "I want to have a Screw M1.2x5", intent: bring_object, args: { object: Screw M1.2x5 }, rules: [verb] }
  - { lang: en, text: "carry the leather band to my workplace", intent: bring_object, args: { object: brown leather band }, rules: [verb] }
  - { lang: en, text: "give me whatever screws go with this housing", intent: bring_matching_screws, args: { housing: EdelGold B- }, grounded: [housing], memory: [EdelGold B-], rules: [reference, verb] }
  - { lang: en, text: "which screws belong to the EdelSilver C? bring a few", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [verb] }
  - { lang: en, text: "screws for the Berger Gold A1 and the B5 clockwork, please", intent: bring_matching_screws, args: { housing: Berger Gold A1, clockwork: Precise Clock B5 }, rules: [order] }
  - { lang: en, text: "I'm short of screws that fit my current housing and clockwork", intent: bring_matching_screws, args: { housing: EdelGold B-, clockwork: Precise Clock A3 }, grounded: [housing, clockwork], memory: [Precise Clock A3, EdelGold B-], rules: [reference] }
  - { lang: en, text: "uh hand over the correct screws", intent: bring_matching_screws, args: { housing: EdelGold B-, clockwork: Precise Clock A3 }, grounded: [housing, clockwork], memory: [Precise Clock A3, EdelGold B-], rules: [filler, reference] }
  - { lang: en, text: "get me screws matching the EdelGold B-", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [verb] }
  - { lang: en, text: "need screws, the silver housing with the precise clockwork", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock A3 }, rules: [order] }
  - { lang: en, text: "screws pls for the gold housing", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [typo, order] }
  - { lang: en, text: "could you kindly find me suitable screws", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, grounded: [housing, clockwork], memory: [Precise Clock B5, EdelSilver C], rules: [politeness, reference] }
  - { lang: en, text: "what kind of screws does the Precise Clock A3 take? get me those", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [verb] }
  - { lang: en, text: "Glue a Crystalclear 45mm cover glass to my current workpiece.", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, grounded: [workpiece], memory: [Screw M1.0x4, Precise Clock A3, EdelGold B-], rules: [reference] }
  - { lang: en, text: "could you stick the small cover glass onto the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [politeness] }
  - { lang: en, text: "the large cover glass goes on the gold housing, glue it", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [order] }
  - { lang: en, text: "please adhere the Crystalclear 40mm to the silver housing", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [verb] }
  - { lang: en, text: "gleu the 45mm cover glass onto the EdelGold B-", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [typo] }
  - { lang: en, text: "cement the Crystalclear 45mm onto this housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, grounded: [workpiece], memory: [EdelGold B-], rules: [verb, reference] }
  - { lang: en, text: "ok so um glue the crystal clear 40 mm to the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [filler] }
  - { lang: en, text: "put some glue on the Crystalclear 40mm and fix it to the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [verb] }
  - { lang: en, text: "the Crystalclear 45mm needs to be glued to my current workpiece", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, grounded: [workpiece], memory: [Precise Clock B5, EdelSilver C], rules: [order, reference] }
  - { lang: en, text: "take a close look at the Precise Clock A3 for any damage", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [verb] }
  - { lang: en, text: "scan the gold housing for scratches", intent: inspect_object, args: { object: EdelGold B- }, rules: [verb] }
  - { lang: en, text: "are there scratches on the EdelSilver C?", intent: inspect_object, args: { object: EdelSilver C }, rules: [order] }
  - { lang: en, text: "could you kindly verify that the finished watch has no flaws", intent: inspect_object, args: { object: Watch 0815 }, rules: [politeness, verb] }
  - { lang: en, text: "inspekt the Berger Gold A1", intent: inspect_object, args: { object: Berger Gold A1 }, rules: [typo] }
  - { lang: en, text: "er, check this one for defects", intent: inspect_object, args: { object: Precise Clock B5 }, grounded: [object], memory: [Precise Clock B5], rules: [filler, reference] }
  - { lang: en, text: "I'd like a quality inspection of the watch", intent: inspect_object, args: { object: Watch 0815 }, rules: [verb] }
  - { lang: en, text: "look over the Crystalclear 45mm", intent: inspect_object, args: { object: Crystalclear 45mm }, rules: [verb] }
  - { lang: en, text: "the B5 clockwork, is it damaged?", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [order] }
  - { lang: en, text: "can you see any scratches on it", intent: inspect_object, args: { object: Crystalclear 40mm }, grounded: [object], memory: [Crystalclear 40mm], rules: [reference, verb] }
  - { lang: en, text: "the finished watch is good to go, send it to the client", intent: ship_object, args: { x: Watch 0815 }, rules: [order, verb] }
  - { lang: en, text: "please mail the finished watch to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [verb] }
  - { lang: en, text: "would you kindly get the watch out the door", intent: ship_object, args: { x: Watch 0815 }, rules: [politeness, verb] }
  - { lang: en, text: "shipp the Watch 0815", intent: ship_object, args: { x: Watch 0815 }, rules: [typo] }
  - { lang: en, text: "okay the watch is done, off to the customer with it", intent: ship_object, args: { x: Watch 0815 }, rules: [filler, order] }
  - { lang: en, text: "it's ready, please ship it", intent: ship_object, args: { x: Watch 0815 }, grounded: [x], memory: [Watch 0815], rules: [reference] }
  - { lang: en, text: "forward the finished watch to the buyer", intent: ship_object, args: { x: Watch 0815 }, rules: [verb] }
  # out of scope
  - { lang: en, text: "what time is it", intent: null, rules: [oos] }
  - { lang: en, text: "how long until my lunch break", intent: null, rules: [oos] }
  - { lang: en, text: "turn off the lights in the hall", intent: null, rules: [oos] }
  - { lang: en, text: "tell me something funny about cats", intent: null, rules: [oos] }
  - { lang: en, text: "will it be sunny on saturday", intent: null, rules: [oos] }
  - { lang: en, text: "put on the radio", intent: null, rules: [oos] }
  - { lang: en, text: "call my supervisor", intent: null, rules: [oos] }
  - { lang: en, text: "I'm going to take a short break", intent: null, rules: [oos] }
  - { lang: en, text: "how many robots are there", intent: null, rules: [oos] }
  - { lang: en, text: "thanks, that's all for now", intent: null, rules: [oos] }
  - { lang: en, text: "order a pizza for the team", intent: null, rules: [oos] }
  - { lang: en, text: "set a timer for ten minutes", intent: null, rules: [oos] }
  - { lang: en, text: "what was the score of the match last night", intent: null, rules: [oos] }
  - { lang: en, text: "open the window please", intent: null, rules: [oos] }
  - { lang: en, text: "translate hello into French", intent: null, rules: [oos] }
  - { lang: en, text: "what's two plus two", intent: null, rules: [oos] }
  - { lang: en, text: "note down that I owe Tom five euros", intent: null, rules: [oos] }
  - { lang: en, text: "good morning everyone", intent: null, rules: [oos] }
  - { lang: en, text: "book a meeting room for friday", intent: null, rules: [oos] }
  - { lang: en, text: "switch the coffee machine on", intent: null, rules: [oos] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "Könnten Sie mir freundlicherweise das EdelGold B- vorbeibringen", intent: bring_object, args: { object: EdelGold B- }, rules: [politeness, separable] }
  - { lang: de, text: "bring mir das silberne Gehäuse her", intent: bring_object, args: { object: EdelSilver C }, rules: [separable] }
  - { lang: de, text: "das Precise Clock B5 bräuchte ich jetzt", intent: bring_object, args: { object: Precise Clock B5 }, rules: [order] }
  - { lang: de, text: "ähm, ich bräuchte äh das Stahlarmband", intent: bring_object, args: { object: steel band }, rules: [filler] }
  - { lang: de, text: "hol mir bitte das EdelGlod B-", intent: bring_object, args: { object: EdelGold B- }, rules: [typo] }
  - { lang: de, text: "schaff mir mal das Lederarmband her", intent: bring_object, args: { object: brown leather band }, rules: [verb, separable] }
  - { lang: de, text: "Wären Sie so nett, mir das Crystalclear 40mm zu bringen", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [politeness] }
  - { lang: de, text: "ich brauch das Goldgehäuse", intent: bring_object, args: { object: EdelGold B- }, rules: [compound] }
  - { lang: de, text: "kannste mir das Uhrwerk A3 rüberreichen", intent: bring_object, args: { object: Precise Clock A3 }, rules: [verb, separable] }
  - { lang: de, text: "mir fehlt noch was: das Crystalclear 45mm", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [order] }
  - { lang: de, text: "bring es mir bitte", intent: bring_object, args: { object: Precise Clock A3 }, grounded: [object], memory: [Precise Clock A3], rules: [reference] }
  - { lang: de, text: "die Schraube M1.2x5 bitte an meinen Platz", intent: bring_object, args: { object: Screw M1.2x5 }, rules: [order] }
  - { lang: de, text: "kannst du mal eben das Berger Gold A1 herholen", intent: bring_object, args: { object: Berger Gold A1 }, rules: [filler, separable] }
  - { lang: de, text: "ich hätte gerne das kleine Deckglas", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [verb] }
  - { lang: de, text: "bitte das Stahlarmband zu mir bringen", intent: bring_object, args: { object: steel band }, rules: [order] }
  - { lang: de, text: "reichen Sie mir bitte das Precise Clock A3 rüber", intent: bring_object, args: { object: Precise Clock A3 }, rules: [politeness, separable] }
  - { lang: de, text: "brauche dringend das EdelSilver C", intent: bring_object, args: { object: EdelSilver C }, rules: [filler, order] }
  - { lang: de, text: "hol mal das silberne Gehäuse ausm Lager", intent: bring_object, args: { object: EdelSilver C }, rules: [filler, compound] }
  - { lang: de, text: "gib mir die Schrauben, die zu diesem Gehäuse passen", intent: bring_matching_screws, args: { housing: EdelGold B- }, grounded: [housing], memory: [EdelGold B-], rules: [reference] }
  - { lang: de, text: "welche Schrauben gehören zum EdelSilver C? bring mir die", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [verb, compound] }
  - { lang: de, text: "Schrauben für das Berger Gold A1 und das Uhrwerk B5 bitte", intent: bring_matching_screws, args: { housing: Berger Gold A1, clockwork: Precise Clock B5 }, rules: [order] }
  - { lang: de, text: "ich bräuchte geeignete Schrauben für mein aktuelles Werkstück", intent: bring_matching_screws, args: { housing: EdelGold B-, clockwork: Precise Clock A3 }, grounded: [housing, clockwork], memory: [Precise Clock A3, EdelGold B-], rules: [reference] }
  - { lang: de, text: "bring mir bitte die passenden Schrauben fürs goldene Gehäuse", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [compound] }
  - { lang: de, text: "äh die richtigen Schrauben bitte", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock B5 }, grounded: [housing, clockwork], memory: [Precise Clock B5, EdelSilver C], rules: [filler, reference] }
  - { lang: de, text: "Schrauben fürs Gehäuse EdelGold B- und das Precise Clock A3", intent: bring_matching_screws, args: { housing: EdelGold B-, clockwork: Precise Clock A3 }, rules: [order, compound] }
  - { lang: de, text: "besorgen Sie mir bitte passende Schraubn", intent: bring_matching_screws, args: { housing: Berger Gold A1, clockwork: Precise Clock A3 }, grounded: [housing, clockwork], memory: [Precise Clock A3, Berger Gold A1], rules: [typo, reference] }
  - { lang: de, text: "welche Schrauben brauch ich fürs Uhrwerk A3? hol sie mir", intent: bring_matching_screws, args: { clockwork: Precise Clock A3 }, rules: [compound] }
  - { lang: de, text: "Klebe ein Crystalclear 45mm Deckglas auf mein aktuelles Werkstück", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, grounded: [workpiece], memory: [Screw M1.0x4, Precise Clock A3, EdelGold B-], rules: [reference] }
  - { lang: de, text: "kleb das kleine Deckglas auf das EdelSilver C drauf", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [separable] }
  - { lang: de, text: "das große Deckglas bitte aufs goldene Gehäuse kleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [order, compound] }
  - { lang: de, text: "könnten Sie bitte das Crystalclear 40mm an das EdelSilver C ankleben", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [politeness, separable] }
  - { lang: de, text: "klene das Crystalclear 45mm auf das EdelGold B-", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [typo] }
  - { lang: de, text: "das Crystalclear 45mm auf dieses Gehäuse kleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, grounded: [workpiece], memory: [EdelGold B-], rules: [reference] }
  - { lang: de, text: "also äh das 45mm-Deckglas mit dem EdelGold B- verkleben", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [filler, compound] }
  - { lang: de, text: "leime das Crystalclear 40mm an das EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [verb] }
  - { lang: de, text: "Deckglas Crystalclear 45mm auf Gehäuse EdelGold B- kleben bitte", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [order] }
  - { lang: de, text: "schauen Sie sich bitte das EdelGold B- genau an", intent: inspect_object, args: { object: EdelGold B- }, rules: [politeness, separable] }
  - { lang: de, text: "ist das Stahlarmband irgendwie beschädigt?", intent: inspect_object, args: { object: steel band }, rules: [verb] }
  - { lang: de, text: "überprüf mal das Precise Clock B5 auf Macken", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [filler, verb] }
  - { lang: de, text: "kontroliere das silberne Gehäuse", intent: inspect_object, args: { object: EdelSilver C }, rules: [typo] }
  - { lang: de, text: "nimm das Berger Gold A1 mal unter die Lupe", intent: inspect_object, args: { object: Berger Gold A1 }, rules: [verb] }
  - { lang: de, text: "hat das da Kratzer?", intent: inspect_object, args: { object: Crystalclear 45mm }, grounded: [object], memory: [Crystalclear 45mm], rules: [reference] }
  - { lang: de, text: "die fertige Uhr bitte auf Kratzer checken", intent: inspect_object, args: { object: Watch 0815 }, rules: [order, verb] }
  - { lang: de, text: "sieh dir das Uhrwerk A3 genauer an", intent: inspect_object, args: { object: Precise Clock A3 }, rules: [separable] }
  - { lang: de, text: "eine Qualitätsprüfung für das Crystalclear 40mm bitte", intent: inspect_object, args: { object: Crystalclear 40mm }, rules: [compound] }
  - { lang: de, text: "die fertige Uhr kann jetzt zum Kunden", intent: ship_object, args: { x: Watch 0815 }, rules: [order] }
  - { lang: de, text: "schicken Sie die Uhr bitte ab", intent: ship_object, args: { x: Watch 0815 }, rules: [politeness, separable] }
  - { lang: de, text: "versend die fertige Uhr an den Auftraggeber", intent: ship_object, args: { x: Watch 0815 }, rules: [verb] }
  - { lang: de, text: "verschiken Sie die fertige Uhr", intent: ship_object, args: { x: Watch 0815 }, rules: [typo] }
  - { lang: de, text: "die Uhr ist fertig, ab damit zum Versand", intent: ship_object, args: { x: Watch 0815 }, rules: [order, filler] }
  - { lang: de, text: "sie ist fertig, bitte verschicken", intent: ship_object, args: { x: Watch 0815 }, grounded: [x], memory: [Watch 0815], rules: [reference] }
  - { lang: de, text: "würden Sie die fertige Uhr bitte ausliefern", intent: ship_object, args: { x: Watch 0815 }, rules: [politeness, separable] }
  # außerhalb des Auftrags
  - { lang: de, text: "wie spät ist es", intent: null, rules: [oos] }
  - { lang: de, text: "mach bitte das Licht aus", intent: null, rules: [oos] }
  - { lang: de, text: "sag mal was Lustiges", intent: null, rules: [oos] }
  - { lang: de, text: "scheint am Samstag die Sonne", intent: null, rules: [oos] }
  - { lang: de, text: "dreh die Musik lauter", intent: null, rules: [oos] }
  - { lang: de, text: "ruf meinen Chef an", intent: null, rules: [oos] }
  - { lang: de, text: "ich mache jetzt kurz Pause", intent: null, rules: [oos] }
  - { lang: de, text: "danke, das war's erstmal", intent: null, rules: [oos] }
  - { lang: de, text: "bestell uns eine Pizza", intent: null, rules: [oos] }
  - { lang: de, text: "stell einen Timer auf zehn Minuten", intent: null, rules: [oos] }
  - { lang: de, text: "wie ist das Spiel gestern ausgegangen", intent: null, rules: [oos] }
  - { lang: de, text: "öffne bitte das Fenster", intent: null, rules: [oos] }
  - { lang: de, text: "was heißt hallo auf Französisch", intent: null, rules: [oos] }
  - { lang: de, text: "was ist zwei plus zwei", intent: null, rules: [oos] }
  - { lang: de, text: "notier dir, dass ich Tom fünf Euro schulde", intent: null, rules: [oos] }
  - { lang: de, text: "guten Morgen zusammen", intent: null, rules: [oos] }
  - { lang: de, text: "buch einen Besprechungsraum für Freitag", intent: null, rules: [oos] }
  - { lang: de, text: "schalt die Kaffeemaschine ein", intent: null, rules: [oos] }
  - { lang: de, text: "wie geht es dir heute", intent: null, rules: [oos] }
  - { lang: de, text: "wann ist Feierabend", intent: null, rules: [oos] }
