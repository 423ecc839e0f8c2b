# yaml-language-server: $schema=../schema/instances.schema.json
# ABox of the MRK4.0 wristwatch scenario (thesis §7.3.1, §7.5). Weights are real enough that the
# drone's payload check decides: housings are too heavy for it, clockworks and glasses are not.
# Names and synonyms per language where they differ (a German worker says "Stahlarmband").

# Housings (Fig. 75)
EdelGold B-:
  concepts: [Edelmeier_Housing, GoldFinish]
  synonyms: { en: [gold housing, EdelGold, Edelgold housing], de: [goldenes Gehäuse, EdelGold, Gehäuse EdelGold] }
  properties:
    location: Storage
    weight_kg: 0.35
    clockwork_diameter_mm: 36
    thread_diameter_mm: 1.0
    hole_depth_mm: 2.5
EdelSilver C:
  concepts: [Edelmeier_Housing]
  synonyms: { en: [silver housing, EdelSilver], de: [silbernes Gehäuse, EdelSilver] }
  properties:
    location: Storage
    weight_kg: 0.3
    clockwork_diameter_mm: 32
    thread_diameter_mm: 1.2
    hole_depth_mm: 3.0
Berger Gold A1:
  concepts: [Berger_Housing, GoldFinish]
  synonyms: { en: [Berger gold housing, Berger housing], de: [goldenes Berger-Gehäuse, Berger-Gehäuse] }
  properties:
    location: Storage
    weight_kg: 0.4
    clockwork_diameter_mm: 36
    thread_diameter_mm: 1.0
    hole_depth_mm: 2.0

# Clockworks
Precise Clock A3:
  concepts: [Clockwork]
  synonyms: { en: [Precise Clock, precise clockwork, A3 clockwork], de: [Precise Clock, Uhrwerk A3, A3-Uhrwerk, Präzisionsuhrwerk] }
  properties:
    location: Storage
    manufacturer: Precise
    weight_kg: 0.06
    clockwork_diameter_mm: 36
    glass_diameter_mm: 45
    flange_thickness_mm: 1.5
Precise Clock B5:
  concepts: [Clockwork]
  synonyms: { en: [B5 clockwork], de: [Uhrwerk B5, B5-Uhrwerk] }
  properties:
    location: Storage
    manufacturer: Precise
    weight_kg: 0.05
    clockwork_diameter_mm: 32
    glass_diameter_mm: 40
    flange_thickness_mm: 1.2

# Cover glasses
Crystalclear 45mm:
  concepts: [CoverGlass]
  synonyms: { en: [45mm cover glass, large cover glass], de: [45mm Deckglas, großes Deckglas] }
  properties:
    location: Storage
    manufacturer: Crystalclear
    weight_kg: 0.02
    glass_diameter_mm: 45
Crystalclear 40mm:
  concepts: [CoverGlass]
  synonyms: { en: [40mm cover glass, small cover glass], de: [40mm Deckglas, kleines Deckglas] }
  properties:
    location: Storage
    manufacturer: Crystalclear
    weight_kg: 0.018
    glass_diameter_mm: 40

# Bands
brown leather band:
  concepts: [Band]
  name: { en: brown leather band, de: braunes Lederarmband }
  synonyms: { en: [leather band, brown band, leather strap], de: [Lederarmband, braunes Armband] }
  properties:
    location: Storage
    weight_kg: 0.04
    material: leather
    colour: brown
    lug_width_mm: 20
steel band:
  concepts: [Band]
  name: { en: steel band, de: Stahlarmband }
  synonyms: { en: [metal bracelet, steel bracelet], de: [Metallarmband, Edelstahlarmband] }
  properties:
    location: Storage
    weight_kg: 0.09
    material: steel
    colour: silver
    lug_width_mm: 20

# Screws (ScrewParameter: the thread must match the housing's holes; the length must cover the
# clockwork's flange plus the hole depth)
Screw M1.0x4:
  concepts: [Screw]
  name: { en: Screw M1.0x4, de: Schraube M1.0x4 }
  synonyms: { en: [M1 screws, small screws], de: [M1-Schrauben, kleine Schrauben] }
  properties:
    location: Storage
    thread_diameter_mm: 1.0
    length_mm: 4
    weight_kg: 0.001
Screw M1.0x3:
  concepts: [Screw]
  name: { en: Screw M1.0x3, de: Schraube M1.0x3 }
  properties:
    location: Storage
    thread_diameter_mm: 1.0
    length_mm: 3
    weight_kg: 0.001
Screw M1.2x5:
  concepts: [Screw]
  name: { en: Screw M1.2x5, de: Schraube M1.2x5 }
  synonyms: { en: [M1.2 screws], de: [M1.2-Schrauben] }
  properties:
    location: Storage
    thread_diameter_mm: 1.2
    length_mm: 5
    weight_kg: 0.0012

# A finished watch waiting at the workplace (ship_object's example, §7.3.3)
Watch 0815:
  concepts: [FinishedWristwatch, GoldFinish]
  name: { en: Watch 0815, de: Uhr 0815 }
  synonyms: { en: [finished watch, the watch], de: [fertige Uhr, die Uhr] }
  properties:
    location: Workplace
    weight_kg: 0.5
