# Held-out utterances for the NLU bench of the MRK4.0 scenario. Hand-written paraphrases of the
# callable tasks (bring_object, ship_object, inspect_object, glue_objects, bring_matching_screws);
# they are NOT training data: the corpus generator never reads this folder, and a test checks that no
# text here equals a generated training example. They include misspellings, lower-case ids, synonyms
# of KB objects and concepts (instances.yaml, concepts.yaml), paraphrased synonyms that are in no list,
# German inflection (das goldene Gehäuse, dem silbernen Gehäuse), utterances without entities and
# out-of-scope requests (intent: null).
#
# Format: entities are listed in the order they occur; `text` is exactly what the utterance says,
# `value` the canonical value (KB instance id) and `entity` the corpus's entity name (`object`).
# packages/nlu-export `parseHeldOut` turns this into examples with start/end offsets.
utterances:
  - text: "could you fetch the gold housing for me"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
  - text: "bring the EdelSilver C over here please"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "I would like the Berger gold housing on my desk"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger gold housing" }
  - text: "get the precise clockwork from storage"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "precise clockwork" }
  - text: "please deliver the B5 clockwork to me"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock B5", text: "B5 clockwork" }
  - text: "i need the large cover glass now"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "large cover glass" }
  - text: "can I have a small cover glass"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "small cover glass" }
  - text: "give me the leather band please"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "leather band" }
  - text: "bring over the metal bracelet"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "steel band", text: "metal bracelet" }
  - text: "I am out of M1 screws, bring some"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.0x4", text: "M1 screws" }
  - text: "go get me Screw M1.0x3 from the shelf"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.0x3", text: "Screw M1.0x3" }
  - text: "could I get the M1.2 screws"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.2x5", text: "M1.2 screws" }
  - text: "bring me the EdelGlod B- please"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGlod B-" }
    note: "misspelling"
  - text: "fetch me the edelgold housing"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "edelgold housing" }
    note: "lower case"
  - text: "I need the brwn leather band"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "brwn leather band" }
    note: "misspelling"
  - text: "get me the presice clock"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "presice clock" }
    note: "misspelling"
  - text: "would you bring me the Crystalclear 45 mm"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "Crystalclear 45 mm" }
    note: "spacing"
  - text: "please get the steel band for me"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "steel band", text: "steel band" }
  - text: "I want the brown band at my workplace"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "brown band" }
  - text: "bring the EdelGold B to me"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B" }
    note: "dash dropped"
  - text: "go and get the silver housing"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "could you hand over the 40mm cover glass"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "40mm cover glass" }
  - text: "grab the Precise Clock B5 and bring it here"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock B5", text: "Precise Clock B5" }
  - text: "bring some small screws to my desk"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.0x4", text: "small screws" }
  - text: "I require the 45mm cover glass"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "45mm cover glass" }
  - text: "pick up the Berger Gold A1 for me"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
  - text: "pass me the A3 clockwork"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "A3 clockwork" }
  - text: "get a leather band over here"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "leather band" }
  - text: "i need screw M1.2x5"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.2x5", text: "screw M1.2x5" }
    note: "lower case"
  - text: "bring me the finished watch"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished watch" }
  - text: "can you bring the steel bracelet"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "steel band", text: "steel bracelet" }
    note: "paraphrased synonym"
  - text: "fetch the golden housing"
    lang: en
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "golden housing" }
    note: "paraphrased synonym"
  - text: "check the gold housing for scratches please"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
  - text: "inspect EdelGold B- for defects"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "please examine the silver housing"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "look at the Berger Gold A1 for damage"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
  - text: "run an inspection on the finished watch"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished watch" }
  - text: "is the assembled watch free of scratches? check it"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "assembled watch" }
  - text: "do a quality check of the Precise Clock A3"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "Precise Clock A3" }
  - text: "have a look at the B5 clockwork"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Precise Clock B5", text: "B5 clockwork" }
  - text: "make sure the large cover glass has no scratches"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "large cover glass" }
  - text: "inspect the cover glass Crystalclear 40mm"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
  - text: "examine the leather band for flaws"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "brown leather band", text: "leather band" }
  - text: "please inspect the metal bracelet"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "steel band", text: "metal bracelet" }
  - text: "check the Watch 0815 before it goes out"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Watch 0815" }
  - text: "could you check the berger gold housing for scratches"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "berger gold housing" }
    note: "lower case"
  - text: "insepct the EdelSilver C"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
    note: "misspelling"
  - text: "scan the finished product for defects"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished product" }
  - text: "please verify that the Edelgold housing is undamaged"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "Edelgold housing" }
  - text: "I want the precise clockwork inspected"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "precise clockwork" }
  - text: "check if the small cover glass is scratched"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "small cover glass" }
  - text: "give the Precise Clock a quick inspection"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "Precise Clock" }
  - text: "let the robot inspect the goldhousing"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldhousing" }
    note: "misspelling"
  - text: "examine the steel band closely"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "steel band", text: "steel band" }
  - text: "check the wristwatch for scratches"
    lang: en
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "wristwatch" }
    note: "paraphrased synonym"
  - text: "send the finished watch to shipping"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished watch" }
  - text: "please ship the finished wristwatch"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished wristwatch" }
  - text: "the assembled watch can go to the customer now"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "assembled watch" }
  - text: "take the finished product to the shipping station"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished product" }
  - text: "Watch 0815 is done, send it off"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Watch 0815" }
  - text: "bring the finished watch to the shipping station"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished watch" }
  - text: "get the assembled watch ready for dispatch and send it"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "assembled watch" }
  - text: "please deliver the finished wristwatch to the shipment desk"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished wristwatch" }
  - text: "send off the finshed watch"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finshed watch" }
    note: "misspelling"
  - text: "ship watch 0815 to the client"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "watch 0815" }
    note: "lower case"
  - text: "the finished product is done, ship it"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished product" }
  - text: "could you send the completed watch to shipping"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "completed watch" }
    note: "paraphrased synonym"
  - text: "move the finished watch to dispatch"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished watch" }
  - text: "i want the watch shipped"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "watch" }
  - text: "it is time to ship the assembled watch"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "assembled watch" }
  - text: "ship it"
    lang: en
    intent: ship_object
    entities: []
    note: "no entity"
  - text: "pack the finished wristwatch and send it away"
    lang: en
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "finished wristwatch" }
  - text: "stick the large cover glass onto the gold housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "large cover glass" }
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
  - text: "glue Crystalclear 40mm on the EdelSilver C"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "please bond the 45mm cover glass to EdelGold B-"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "45mm cover glass" }
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "attach the small cover glass to the silver housing using glue"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "small cover glass" }
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "I need the Crystalclear 45mm glued onto the Edelgold housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "Crystalclear 45mm" }
      - { entity: object, value: "EdelGold B-", text: "Edelgold housing" }
  - text: "glue the 40mm cover glass onto my EdelSilver C"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "40mm cover glass" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "put glue on the large cover glass and fix it to the EdelGold"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "large cover glass" }
      - { entity: object, value: "EdelGold B-", text: "EdelGold" }
  - text: "can you glue the Crystalclear 45mm to the silver housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "Crystalclear 45mm" }
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "glue the cristalclear 40mm to the gold housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "cristalclear 40mm" }
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
    note: "misspelling"
  - text: "stick the small cover glass on the edelsilver c"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "small cover glass" }
      - { entity: object, value: "EdelSilver C", text: "edelsilver c" }
    note: "lower case"
  - text: "bond the big cover glass with the gold housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "big cover glass" }
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
    note: "paraphrased synonym"
  - text: "glue the 45mm cover glass onto the workpiece EdelSilver C"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "45mm cover glass" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "fix the Crystalclear 40mm onto EdelGold B- with adhesive"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "please glue these together: large cover glass and silver housing"
    lang: en
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "large cover glass" }
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "I need fitting screws for the EdelGold B-"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "bring screws that fit the silver housing"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
  - text: "get me suitable screws for the Berger Gold A1 and the Precise Clock B5"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
      - { entity: object, value: "Precise Clock B5", text: "Precise Clock B5" }
  - text: "which screws do I need for the gold housing and the A3 clockwork? bring some"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
      - { entity: object, value: "Precise Clock A3", text: "A3 clockwork" }
  - text: "bring the right screws"
    lang: en
    intent: bring_matching_screws
    entities: []
    note: "no entity"
  - text: "I need screws that match this housing"
    lang: en
    intent: bring_matching_screws
    entities: []
    note: "no entity"
  - text: "fetch screws of the correct size for the EdelSilver C"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "get the proper screws for Berger gold housing with the precise clockwork"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger gold housing" }
      - { entity: object, value: "Precise Clock A3", text: "precise clockwork" }
  - text: "what screws fit the Edelgold housing and the B5 clockwork, bring them to me"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "Edelgold housing" }
      - { entity: object, value: "Precise Clock B5", text: "B5 clockwork" }
  - text: "bring me screws suitable for the EdelSilver C and the Precise Clock A3"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
      - { entity: object, value: "Precise Clock A3", text: "Precise Clock A3" }
  - text: "I need the matching screws for the berger gold A1"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Berger Gold A1", text: "berger gold A1" }
    note: "lower case"
  - text: "hand me screws that fit"
    lang: en
    intent: bring_matching_screws
    entities: []
    note: "no entity"
  - text: "screws for the gold housing please, the ones that fit"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "gold housing" }
  - text: "get the corect screws for the silver housing"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "silver housing" }
    note: "misspelling"
  - text: "I am mounting the Precise Clock B5 into the EdelSilver C, bring matching screws"
    lang: en
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Precise Clock B5", text: "Precise Clock B5" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "what is the weather like today"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "tell me a joke"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "switch off the lights in the hall"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "paint the gold housing red"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "how many robots are charging right now"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "order pizza for the team"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "play some music"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "what time is my next break"
    lang: en
    intent: null
    entities: []
    note: "out of scope"
  - text: "bring mir bitte das goldene Gehäuse"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "ich hätte gern das silberne Gehäuse"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "silberne Gehäuse" }
    note: "inflection"
  - text: "hol bitte das braune Lederarmband aus dem Lager"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "braune Lederarmband" }
    note: "inflection"
  - text: "kannst du das Stahlarmband holen"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "steel band", text: "Stahlarmband" }
  - text: "ich benötige das Lederarmband"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "Lederarmband" }
  - text: "bringe mir die M1 screws"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.0x4", text: "M1 screws" }
  - text: "ich brauche dringend den EdelGold B-"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "hol mir das Uhrwerk Precise Clock A3"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock A3", text: "Precise Clock A3" }
  - text: "bring das große Deckglas zu mir"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "große Deckglas" }
    note: "paraphrased synonym"
  - text: "gib mir bitte das kleine Deckglas"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "kleine Deckglas" }
    note: "paraphrased synonym"
  - text: "ich brauche die Schraube M1.0x3"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Screw M1.0x3", text: "Schraube M1.0x3" }
    note: "translated id"
  - text: "kannst du mir die EdelSilver C holen"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "bring mir das goldene Gehäuse an den Arbeitsplatz"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "hol das Berger Gold A1 her"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
  - text: "ich will das Stahlarmbant haben"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "steel band", text: "Stahlarmbant" }
    note: "misspelling"
  - text: "holl mir das Lederarmband"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "brown leather band", text: "Lederarmband" }
    note: "misspelling"
  - text: "bring bitte die fertige Uhr her"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "ich brauche das B5 Uhrwerk"
    lang: de
    intent: bring_object
    entities:
      - { entity: object, value: "Precise Clock B5", text: "B5 Uhrwerk" }
    note: "paraphrased synonym"
  - text: "überprüfe das goldene Gehäuse auf Kratzer"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "kontrolliere bitte die fertige Uhr"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "sieh dir das silberne Gehäuse genau an"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelSilver C", text: "silberne Gehäuse" }
    note: "inflection"
  - text: "ist das Berger Gold A1 zerkratzt? prüf das"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
  - text: "inspiziere das Uhrwerk Precise Clock B5"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Precise Clock B5", text: "Precise Clock B5" }
  - text: "bitte untersuche das Stahlarmband auf Schäden"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "steel band", text: "Stahlarmband" }
  - text: "prüfe ob die Uhr fehlerfrei ist"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Uhr" }
  - text: "mach eine Qualitätskontrolle vom EdelGold B-"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "kontroliere das braune Lederarmband"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "brown leather band", text: "braune Lederarmband" }
    note: "misspelling and inflection"
  - text: "lass das große Deckglas inspizieren"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "große Deckglas" }
    note: "paraphrased synonym"
  - text: "schau nach ob das goldene Gehäuse Kratzer hat"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "überprüf bitte den Crystalclear 40mm"
    lang: de
    intent: inspect_object
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
  - text: "schicke die fertige Uhr an den Kunden"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "die Uhr ist fertig, ab zum Versand damit"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Uhr" }
  - text: "bring die fertige Uhr zur Versandstation"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "verschicke die Watch 0815"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Watch 0815" }
  - text: "bitte die Uhr versenden"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "Uhr" }
  - text: "die fertige Uhr kann jetzt raus zum Kunden"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "versende bitte die fertige Urh"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Urh" }
    note: "misspelling"
  - text: "gib die fertige Uhr in den Versand"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "schick sie ab"
    lang: de
    intent: ship_object
    entities: []
    note: "no entity"
  - text: "liefere die fertige Uhr aus"
    lang: de
    intent: ship_object
    entities:
      - { entity: object, value: "Watch 0815", text: "fertige Uhr" }
  - text: "klebe das große Deckglas auf das goldene Gehäuse"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "große Deckglas" }
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "bitte das kleine Deckglas an das silberne Gehäuse kleben"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "kleine Deckglas" }
      - { entity: object, value: "EdelSilver C", text: "silberne Gehäuse" }
    note: "inflection"
  - text: "verklebe den Crystalclear 45mm mit dem EdelGold B-"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "Crystalclear 45mm" }
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
  - text: "kleb mal den Crystalclear 40mm auf die EdelSilver C"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "das große Deckglas muss auf das silberne Gehäuse geklebt werden"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "große Deckglas" }
      - { entity: object, value: "EdelSilver C", text: "silberne Gehäuse" }
    note: "inflection"
  - text: "befestige das kleine Deckglas mit Kleber am goldenen Gehäuse"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "kleine Deckglas" }
      - { entity: object, value: "EdelGold B-", text: "goldenen Gehäuse" }
    note: "dative inflection"
  - text: "klebe den Cristalclear 45mm an das EdelSilver C"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 45mm", text: "Cristalclear 45mm" }
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
    note: "misspelling"
  - text: "verkleb das Crystalclear 40mm mit dem goldenen Gehäuse"
    lang: de
    intent: glue_objects
    entities:
      - { entity: object, value: "Crystalclear 40mm", text: "Crystalclear 40mm" }
      - { entity: object, value: "EdelGold B-", text: "goldenen Gehäuse" }
    note: "dative inflection"
  - text: "ich brauche Schrauben, die zum goldenen Gehäuse passen"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "goldenen Gehäuse" }
    note: "dative inflection"
  - text: "bring mir die richtigen Schrauben"
    lang: de
    intent: bring_matching_screws
    entities: []
    note: "no entity"
  - text: "welche Schrauben passen zum silbernen Gehäuse? bring sie mir"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "silbernen Gehäuse" }
    note: "dative inflection"
  - text: "hol passende Schrauben für das Berger Gold A1 und das Precise Clock B5"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Berger Gold A1", text: "Berger Gold A1" }
      - { entity: object, value: "Precise Clock B5", text: "Precise Clock B5" }
  - text: "ich brauche die passenden Schrauben für EdelGold B- mit dem A3 clockwork"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelGold B-", text: "EdelGold B-" }
      - { entity: object, value: "Precise Clock A3", text: "A3 clockwork" }
  - text: "gib mir Schrauben in der richtigen Größe für die EdelSilver C"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "EdelSilver C" }
  - text: "bring mir pasende Schrauben"
    lang: de
    intent: bring_matching_screws
    entities: []
    note: "misspelling, no entity"
  - text: "ich baue das Precise Clock A3 ins goldene Gehäuse, hol die passenden Schrauben"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "Precise Clock A3", text: "Precise Clock A3" }
      - { entity: object, value: "EdelGold B-", text: "goldene Gehäuse" }
    note: "inflection"
  - text: "hol die Schrauben, die für das silberne Gehäuse passen"
    lang: de
    intent: bring_matching_screws
    entities:
      - { entity: object, value: "EdelSilver C", text: "silberne Gehäuse" }
    note: "inflection"
  - text: "wie wird das Wetter morgen"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
  - text: "erzähl mir einen Witz"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
  - text: "mach das Licht aus"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
  - text: "male das goldene Gehäuse rot an"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
  - text: "wann ist Mittagspause"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
  - text: "spiel etwas Musik"
    lang: de
    intent: null
    entities: []
    note: "out of scope"
