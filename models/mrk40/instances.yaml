# yaml-language-server: $schema=../schema/instances.schema.json
# ABox of the MRK4.0 wristwatch scenario (thesis §7.3.1, §7.5). Weights are real enough that the
# drone's payload check decides: housings are too heavy for it, clockworks and glasses are not.

# Housings (Fig. 75)
EdelGold B-:
  concepts: [Edelmeier_Housing, GoldFinish]
  synonyms: [gold housing, EdelGold, Edelgold housing, goldenes Gehäuse]
  properties:
    location: Storage
    weight_kg: 0.35
    clockwork_diameter_mm: 36
    thread_diameter_mm: 1.0
    hole_depth_mm: 2.5
EdelSilver C:
  concepts: [Edelmeier_Housing]
  synonyms: [silver housing, silbernes Gehäuse]
  properties:
    location: Storage
    weight_kg: 0.3
    clockwork_diameter_mm: 32
    thread_diameter_mm: 1.2
    hole_depth_mm: 3.0
Berger Gold A1:
  concepts: [Berger_Housing, GoldFinish]
  synonyms: [Berger gold housing]
  properties:
    location: Storage
    weight_kg: 0.4
    clockwork_diameter_mm: 36
    thread_diameter_mm: 1.0
    hole_depth_mm: 2.0

# Clockworks
Precise Clock A3:
  concepts: [Clockwork]
  synonyms: [Precise Clock, precise clockwork, A3 clockwork]
  properties:
    location: Storage
    manufacturer: Precise
    weight_kg: 0.06
    clockwork_diameter_mm: 36
    glass_diameter_mm: 45
    flange_thickness_mm: 1.5
Precise Clock B5:
  concepts: [Clockwork]
  synonyms: [B5 clockwork]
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
  synonyms: [45mm cover glass, large cover glass]
  properties:
    location: Storage
    manufacturer: Crystalclear
    weight_kg: 0.02
    glass_diameter_mm: 45
Crystalclear 40mm:
  concepts: [CoverGlass]
  synonyms: [40mm cover glass, small cover glass]
  properties:
    location: Storage
    manufacturer: Crystalclear
    weight_kg: 0.018
    glass_diameter_mm: 40

# Bands
brown leather band:
  concepts: [Band]
  name: brown leather band
  synonyms: [leather band, brown band, braunes Lederarmband, Lederarmband]
  properties:
    location: Storage
    weight_kg: 0.04
    material: leather
    colour: brown
    lug_width_mm: 20
steel band:
  concepts: [Band]
  synonyms: [metal bracelet, Stahlarmband]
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
  synonyms: [M1 screws, small screws]
  properties:
    location: Storage
    thread_diameter_mm: 1.0
    length_mm: 4
    weight_kg: 0.001
Screw M1.0x3:
  concepts: [Screw]
  properties:
    location: Storage
    thread_diameter_mm: 1.0
    length_mm: 3
    weight_kg: 0.001
Screw M1.2x5:
  concepts: [Screw]
  synonyms: [M1.2 screws]
  properties:
    location: Storage
    thread_diameter_mm: 1.2
    length_mm: 5
    weight_kg: 0.0012

# A finished watch waiting at the workplace (ship_object's example, §7.3.3)
Watch 0815:
  concepts: [FinishedWristwatch, GoldFinish]
  synonyms: [finished watch, the watch, die Uhr]
  properties:
    location: Workplace
    weight_kg: 0.5
