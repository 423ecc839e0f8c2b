# Overfitting check 1 of helper nlu12 (issue 12): 20 requests per language written before the engine
# was changed or run on them, by paraphrase rules that paraphrases.yaml does not use. Never read by the
# corpus generator or the engine; a test checks that no sentence shape occurs in the training corpus.
# Same format as paraphrases.yaml.
#
# Rules:
#   nominal     the request as a noun phrase ("an inspection of …", "Versand der …")
#   question    asked as a question about possibility ("is it possible to …", "ginge es, dass …")
#   reason      with the reason or the situation around it ("the customer is waiting, so …")
#   colloquial  slang or dialect ("gimme", "haste mal", "pappen")
#   phrasal     an English phrasal verb or a German particle verb no training sentence has
#   idiom       a fixed expression ("give it a once-over", "einen Blick werfen auf")
#   ellipsis    a fragment without a verb
#   instrument  the tool or material named ("using adhesive", "mithilfe von Klebstoff")
#   oos         out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "is it possible to have the steel band delivered here", intent: bring_object, args: { object: steel band }, rules: [question] }
  - { lang: en, text: "gimme the Berger housing", intent: bring_object, args: { object: Berger Gold A1 }, rules: [colloquial] }
  - { lang: en, text: "my bench has no 40mm cover glass yet, send one over", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [reason] }
  - { lang: en, text: "delivery of the EdelSilver to my station, please", intent: bring_object, args: { object: EdelSilver C }, rules: [nominal] }
  - { lang: en, text: "the EdelGold B- is waiting for its screws, can you sort that out", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [reason, phrasal] }
  - { lang: en, text: "what screws would the Precise Clock B5 need? fetch them over", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [question] }
  - { lang: en, text: "a handful of screws that suit the Berger Gold A1", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [ellipsis] }
  - { lang: en, text: "I'll be mounting the A3 clockwork into the silver housing, get the screws for that ready", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock A3 }, rules: [reason] }
  - { lang: en, text: "could the small cover glass be bonded onto the EdelSilver C", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [question] }
  - { lang: en, text: "gluing job: 45mm cover glass on the gold housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [nominal, ellipsis] }
  - { lang: en, text: "fasten the Crystalclear 40mm to the silver housing using adhesive", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [instrument] }
  - { lang: en, text: "stick down the large cover glass on the Berger gold housing", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [phrasal] }
  - { lang: en, text: "give the EdelSilver C a once-over", intent: inspect_object, args: { object: EdelSilver C }, rules: [idiom] }
  - { lang: en, text: "could you check out the B5 clockwork for me", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [phrasal] }
  - { lang: en, text: "an inspection of the leather band, please", intent: inspect_object, args: { object: brown leather band }, rules: [nominal] }
  - { lang: en, text: "I'm worried the 45mm cover glass got scratched, have a robot examine it", intent: inspect_object, args: { object: Crystalclear 45mm }, rules: [reason] }
  - { lang: en, text: "the customer is waiting for the finished watch, get it on its way", intent: ship_object, args: { x: Watch 0815 }, rules: [reason, idiom] }
  - { lang: en, text: "shipping for Watch 0815, please", intent: ship_object, args: { x: Watch 0815 }, rules: [nominal] }
  - { lang: en, text: "can the finished watch go off to the client today", intent: ship_object, args: { x: Watch 0815 }, rules: [question] }
  - { lang: en, text: "wrap up the finished watch and get it to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [phrasal] }
  - { lang: en, text: "what's the wifi password", intent: null, rules: [oos] }
  - { lang: en, text: "how do I request a day off", intent: null, rules: [oos] }
  - { lang: en, text: "remind me about the safety training", intent: null, rules: [oos] }
  - { lang: en, text: "is the canteen open yet", intent: null, rules: [oos] }
  - { lang: en, text: "who is on the late shift", intent: null, rules: [oos] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "ginge es, dass mir jemand das Stahlarmband bringt", intent: bring_object, args: { object: steel band }, rules: [question] }
  - { lang: de, text: "haste mal das Berger-Gehäuse für mich", intent: bring_object, args: { object: Berger Gold A1 }, rules: [colloquial] }
  - { lang: de, text: "an meinem Platz fehlt das kleine Deckglas, schick mir eins", intent: bring_object, args: { object: Crystalclear 40mm }, rules: [reason] }
  - { lang: de, text: "Lieferung des Lederarmbands an meinen Arbeitsplatz, bitte", intent: bring_object, args: { object: brown leather band }, rules: [nominal] }
  - { lang: de, text: "das EdelGold B- wartet noch auf seine Schrauben, kümmer dich bitte darum", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [reason] }
  - { lang: de, text: "was für Schrauben braucht das Uhrwerk B5? besorg die mal", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [question] }
  - { lang: de, text: "ein paar Schrauben, die ans Berger Gold A1 passen", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [ellipsis] }
  - { lang: de, text: "ich setze gleich das Uhrwerk A3 ins silberne Gehäuse ein, dafür brauche ich die Schrauben", intent: bring_matching_screws, args: { housing: EdelSilver C, clockwork: Precise Clock A3 }, rules: [reason] }
  - { lang: de, text: "ließe sich das kleine Deckglas auf das EdelSilver C kleben", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [question] }
  - { lang: de, text: "Klebearbeit: 45mm Deckglas aufs goldene Gehäuse", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelGold B- }, rules: [nominal, ellipsis] }
  - { lang: de, text: "befestige das Crystalclear 40mm mithilfe von Klebstoff am silbernen Gehäuse", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [instrument] }
  - { lang: de, text: "papp das große Deckglas aufs Berger-Gehäuse", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [colloquial] }
  - { lang: de, text: "wirf mal einen Blick auf das EdelSilver C", intent: inspect_object, args: { object: EdelSilver C }, rules: [idiom] }
  - { lang: de, text: "könnte jemand das Uhrwerk B5 durchchecken", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [question, phrasal] }
  - { lang: de, text: "eine Kontrolle des Lederarmbands, bitte", intent: inspect_object, args: { object: brown leather band }, rules: [nominal] }
  - { lang: de, text: "ich glaube, das 45mm Deckglas hat was abbekommen, sieh bitte nach", intent: inspect_object, args: { object: Crystalclear 45mm }, rules: [reason, phrasal] }
  - { lang: de, text: "der Kunde wartet schon auf die fertige Uhr, schick sie los", intent: ship_object, args: { x: Watch 0815 }, rules: [reason, phrasal] }
  - { lang: de, text: "Versand der Uhr 0815, bitte", intent: ship_object, args: { x: Watch 0815 }, rules: [nominal] }
  - { lang: de, text: "kann die fertige Uhr heute noch an den Kunden rausgehen", intent: ship_object, args: { x: Watch 0815 }, rules: [question] }
  - { lang: de, text: "pack die fertige Uhr ein und ab zum Kunden damit", intent: ship_object, args: { x: Watch 0815 }, rules: [colloquial] }
  - { lang: de, text: "wie ist das WLAN-Passwort", intent: null, rules: [oos] }
  - { lang: de, text: "wann macht die Kantine auf", intent: null, rules: [oos] }
  - { lang: de, text: "wer hat heute Spätschicht", intent: null, rules: [oos] }
  - { lang: de, text: "erinnere mich an die Sicherheitsschulung", intent: null, rules: [oos] }
  - { lang: de, text: "wie beantrage ich Urlaub", intent: null, rules: [oos] }
