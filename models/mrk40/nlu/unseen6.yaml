# Overfitting check 6 (helper nlu12d, issue 12): 20 requests per language written before the changes
# of nlu12d and before the engine was run on them, by rules that neither paraphrases.yaml nor
# unseen1..5.yaml uses. Same format as paraphrases.yaml.
#
# Rules:
#   story        the request at the end of a short story of what the worker did or what happened
#                ("I've polished the housing and fitted the strap, now …", "mir ist vorhin … runtergefallen")
#   passive      an agentless passive or "is to be" as the whole request ("the steel band is to be
#                brought …", "… muss gebracht werden", "… ist zu versenden", "… gehört geklebt")
#   fleet        a condition about the robots, not the object ("if a robot is free …", "falls ein Roboter Zeit hat")
#   onlythis     the other task ruled out next to the request ("don't glue anything, just check …",
#                "nicht das Gehäuse selber, nur die Schrauben …")
#   jargon       shop-floor and watchmaker jargon and abbreviations ("QC", "QS", "45er", "case", "crystal", "Werk")
#   regional     regional words: British English ("chuck us", "cheers"), Austrian and Swiss German
#                ("heast", "gschwind", "schau", "Grüezi", "parat", "spedieren")
#   germanenglish English from a German native speaker (German word order, "until" for "by", "become"
#                for "get", "have it ready" order)
#   formal       written-office English ("kindly arrange for …")
#   konjunktiv   German Konjunktiv I and II ("man klebe …", "ich bräuchte …", "passen täten", "sollte man")
#   oos          out of scope: must be turned away
workerLocation: Workplace
utterances:
  # ── English ─────────────────────────────────────────────────────────────────────────────────
  - { lang: en, text: "I've polished the case and fitted the pushers, and now I'm waiting on the Precise Clock A3, can it come to me", intent: bring_object, args: { object: Precise Clock A3 }, rules: [story] }
  - { lang: en, text: "the steel band is to be brought to my workplace", intent: bring_object, args: { object: steel band }, rules: [passive] }
  - { lang: en, text: "if a robot is free, the EdelSilver C over to my bench please", intent: bring_object, args: { object: EdelSilver C }, rules: [fleet] }
  - { lang: en, text: "cheers mate, chuck us the 45mm cover glass", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [regional] }
  - { lang: en, text: "Please bring me the screws for the Berger Gold A1 until ten o'clock", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [germanenglish] }
  - { lang: en, text: "I've put the B5 clockwork in already but there are no screws for it on my bench, get me the right ones", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [story] }
  - { lang: en, text: "screws for the EdelGold B- are needed at my place", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [passive] }
  - { lang: en, text: "don't bring the housing itself, just the screws that fit the EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [onlythis] }
  - { lang: en, text: "the small cover glass is to be glued onto the EdelGold B-", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [passive] }
  - { lang: en, text: "45mm crystal onto the Berger case, glue job", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [jargon] }
  - { lang: en, text: "when a robot has a free arm, glue the Crystalclear 40mm to the silver housing", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [fleet] }
  - { lang: en, text: "Can you glue please the large cover glass on the EdelSilver C? I have it now ready.", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [germanenglish] }
  - { lang: en, text: "don't glue anything, just check the EdelGold B-", intent: inspect_object, args: { object: EdelGold B- }, rules: [onlythis] }
  - { lang: en, text: "QC on the brown leather band please", intent: inspect_object, args: { object: brown leather band }, rules: [jargon] }
  - { lang: en, text: "I dropped the Precise Clock B5 earlier and now it ticks funny, somebody should look at it", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [story] }
  - { lang: en, text: "kindly arrange for the steel band to be inspected", intent: inspect_object, args: { object: steel band }, rules: [formal, passive] }
  - { lang: en, text: "Watch 0815 is to be shipped today", intent: ship_object, args: { x: Watch 0815 }, rules: [passive] }
  - { lang: en, text: "if one of the robots has time, the finished watch can go out to the customer", intent: ship_object, args: { x: Watch 0815 }, rules: [fleet] }
  - { lang: en, text: "no more checks, just ship the finished watch", intent: ship_object, args: { x: Watch 0815 }, rules: [onlythis] }
  - { lang: en, text: "I have the watch finished, it must today to the customer, can you send it?", intent: ship_object, args: { x: Watch 0815 }, rules: [germanenglish] }
  - { lang: en, text: "I did the stock list this morning and now my back hurts, call the first-aider", intent: null, rules: [oos, story] }
  - { lang: en, text: "the coffee machine is to be descaled", intent: null, rules: [oos, passive] }
  - { lang: en, text: "if a robot is free, it could water the plants in the office", intent: null, rules: [oos, fleet] }
  - { lang: en, text: "not the radio, just switch on the fan", intent: null, rules: [oos, onlythis] }
  - { lang: en, text: "when do I become my salary this month?", intent: null, rules: [oos, germanenglish] }
  # ── Deutsch ─────────────────────────────────────────────────────────────────────────────────
  - { lang: de, text: "ich hab das Gehäuse poliert und die Drücker eingesetzt, jetzt fehlt mir nur noch das Präzisionsuhrwerk", intent: bring_object, args: { object: Precise Clock A3 }, rules: [story] }
  - { lang: de, text: "das Stahlarmband muss an meinen Arbeitsplatz gebracht werden", intent: bring_object, args: { object: steel band }, rules: [passive] }
  - { lang: de, text: "falls gerade ein Roboter frei ist, das EdelSilver C bitte zu mir", intent: bring_object, args: { object: EdelSilver C }, rules: [fleet] }
  - { lang: de, text: "heast, bring ma gschwind das 45mm Deckglas", intent: bring_object, args: { object: Crystalclear 45mm }, rules: [regional] }
  - { lang: de, text: "ich bräuchte die Schrauben, die zum Berger Gold A1 passen täten", intent: bring_matching_screws, args: { housing: Berger Gold A1 }, rules: [konjunktiv] }
  - { lang: de, text: "das Werk B5 sitzt schon drin, aber Schrauben hab ich keine dafür, besorg mir die passenden", intent: bring_matching_screws, args: { clockwork: Precise Clock B5 }, rules: [story, jargon] }
  - { lang: de, text: "für das EdelGold B- werden noch Schrauben benötigt", intent: bring_matching_screws, args: { housing: EdelGold B- }, rules: [passive] }
  - { lang: de, text: "nicht das Gehäuse selber, nur die Schrauben fürs EdelSilver C", intent: bring_matching_screws, args: { housing: EdelSilver C }, rules: [onlythis] }
  - { lang: de, text: "das kleine Deckglas gehört aufs EdelGold B- geklebt", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelGold B- }, rules: [passive, regional] }
  - { lang: de, text: "45er Glas aufs Berger-Gehäuse, Klebejob", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: Berger Gold A1 }, rules: [jargon] }
  - { lang: de, text: "wenn ein Roboter Zeit hat, soll er das Crystalclear 40mm aufs silberne Gehäuse kleben", intent: glue_objects, args: { part: Crystalclear 40mm, workpiece: EdelSilver C }, rules: [fleet] }
  - { lang: de, text: "man klebe das große Deckglas auf das EdelSilver C", intent: glue_objects, args: { part: Crystalclear 45mm, workpiece: EdelSilver C }, rules: [konjunktiv] }
  - { lang: de, text: "nichts kleben, nur das EdelGold B- prüfen", intent: inspect_object, args: { object: EdelGold B- }, rules: [onlythis] }
  - { lang: de, text: "QS fürs braune Lederarmband, bitte", intent: inspect_object, args: { object: brown leather band }, rules: [jargon] }
  - { lang: de, text: "mir ist vorhin das Uhrwerk B5 runtergefallen und jetzt tickt es komisch, schau es dir bitte an", intent: inspect_object, args: { object: Precise Clock B5 }, rules: [story, regional] }
  - { lang: de, text: "das Stahlarmband sollte man sich mal genauer anschauen", intent: inspect_object, args: { object: steel band }, rules: [konjunktiv] }
  - { lang: de, text: "die Uhr 0815 ist heute noch zu versenden", intent: ship_object, args: { x: Watch 0815 }, rules: [passive] }
  - { lang: de, text: "wenn einer der Roboter Zeit hat, kann die fertige Uhr zum Kunden raus", intent: ship_object, args: { x: Watch 0815 }, rules: [fleet] }
  - { lang: de, text: "keine Prüfung mehr, die fertige Uhr einfach verschicken", intent: ship_object, args: { x: Watch 0815 }, rules: [onlythis] }
  - { lang: de, text: "Grüezi, die fertige Uhr ist parat, bitte an den Kunden spedieren", intent: ship_object, args: { x: Watch 0815 }, rules: [regional] }
  - { lang: de, text: "ich hab heut früh die Inventur gemacht und jetzt tut mir der Rücken weh, ruf bitte die Sanitäterin", intent: null, rules: [oos, story] }
  - { lang: de, text: "die Kaffeemaschine muss entkalkt werden", intent: null, rules: [oos, passive] }
  - { lang: de, text: "falls ein Roboter frei ist, könnte er die Blumen im Büro gießen", intent: null, rules: [oos, fleet] }
  - { lang: de, text: "nicht das Radio, nur den Ventilator einschalten", intent: null, rules: [oos, onlythis] }
  - { lang: de, text: "heast, wann gibt's heut die Jause?", intent: null, rules: [oos, regional] }
