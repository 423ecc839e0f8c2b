# yaml-language-server: $schema=../schema/concepts.schema.json
# TBox of the MRK4.0 wristwatch scenario (thesis ch. 7). Built-in concepts (LocationEntity, Object,
# Robot, the *Skill concepts, GraspableEntity, StorableEntity, GlueableEntity, InspectableEntity, …)
# are provided by the system and not repeated here.

# ── Robots (§7.3.2, Table 4) ───────────────────────────────────────────────────────────────────
MiR200:
  parents: [Robot, MoveSkill]
  description: Mobile Industrial Robots platform
  properties:
    payload_kg: 100
    speed_mps: 1.0
UR_Arm:
  parents: [Robot, GrabSkill]
  description: Universal Robots arm
  properties:
    gripper: textile
MobiPick:
  # MiR platform + UR arm + a shelf on the MiR: the combination gains `store` (Fig. 79, red arrow).
  parents: [MiR200, UR_Arm, StoreSkill]
  description: DFKI's MobiPick, a MiR with a UR arm and a shelf
  override:
    payload_kg: 10
MiR_Toolbox:
  parents: [MiR200, StoreSkill]
  description: MiR platform equipped with a toolbox
Baxter:
  parents: [Robot, GrabSkill]
  description: Rethink Robotics Baxter with simple grippers
  properties:
    gripper: metal
MobilityBase:
  parents: [Robot, MoveSkill]
  description: Dataspeed Mobility Base with Mecanum wheels
  properties:
    speed_mps: 0.8
Baxter_Mobile:
  parents: [Baxter, MobilityBase]
  description: Baxter on a Mobility Base, a mobile grabber
YuMi:
  parents: [Robot, GlueSkill, InspectSkill]
  description: ABB YuMi with a camera arm and a precise gripper arm
Kuka:
  parents: [Robot, InspectSkill]
  description: Kuka arm with a camera on its end effector
Sawyer:
  parents: [Robot, GrabSkill]
  description: Rethink Robotics Sawyer at the shipping table
  properties:
    gripper: textile
Mavic2:
  parents: [Robot, MoveSkill, StoreSkill, GrabSkill]
  description: DJI Mavic 2 drone; flies only in the drone zone and carries little
  properties:
    payload_kg: 0.15
    speed_mps: 4.0
    gripper: textile

# ── Size and joining interfaces (Fig. 76) ──────────────────────────────────────────────────────
HousingClockworkInterface:
  description: Housing and clockwork fit when these diameters are equal
  properties:
    clockwork_diameter_mm: null
ClockworkGlassInterface:
  description: Clockwork and cover glass fit when these diameters are equal
  properties:
    glass_diameter_mm: null
ScrewParameter:
  description: Screw and screw hole must agree on the thread diameter
  properties:
    thread_diameter_mm: null
ScrewHole:
  parents: [ScrewParameter]
  properties:
    hole_depth_mm: null
Screwable:
  # A part screwed onto a housing: its thickness adds to the screw length needed.
  parents: [ScrewableEntity]
  properties:
    flange_thickness_mm: null

# ── Wristwatch components (§7.3.1, Fig. 74–76) ─────────────────────────────────────────────────
WatchComponent:
  parents: [Object, GraspableEntity, StorableEntity]
  properties:
    weight_kg: null
    manufacturer: null
GoldFinish:
  # Gold surfaces are inspected for scratches and may only be touched by a textile gripper.
  parents: [InspectableEntity]
  properties:
    finish: gold
    required_gripper: textile
Housing:
  parents: [WatchComponent, HousingClockworkInterface, ScrewHole]
  synonyms: [housing, case, watch case, Gehäuse, Uhrengehäuse]
Edelmeier_Housing:
  parents: [Housing, GlueableEntity]
  override:
    manufacturer: Edelmeier
Berger_Housing:
  parents: [Housing]
  override:
    manufacturer: Berger
Clockwork:
  parents: [WatchComponent, HousingClockworkInterface, ClockworkGlassInterface, Screwable, InspectableEntity]
  synonyms: [clockwork, movement, Uhrwerk]
CoverGlass:
  parents: [WatchComponent, ClockworkGlassInterface, GlueableEntity]
  synonyms: [cover glass, glass, crystal, Deckglas, Glas]
Band:
  parents: [WatchComponent]
  synonyms: [band, bracelet, strap, Armband]
  properties:
    material: null
    colour: null
    lug_width_mm: null
Screw:
  parents: [Object, GraspableEntity, StorableEntity, ScrewParameter, ScrewableEntity]
  synonyms: [screw, screws, Schraube, Schrauben]
  properties:
    length_mm: null
    weight_kg: null
FinishedWristwatch:
  parents: [Object, GraspableEntity, StorableEntity, InspectableEntity]
  synonyms: [finished wristwatch, finished watch, finished product, assembled watch, watch, fertige Uhr, Uhr]
  properties:
    weight_kg: null
