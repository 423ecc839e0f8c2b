# yaml-language-server: $schema=../schema/concepts.schema.json
# TBox of the virtual workshop (thesis §8.1). Built-in concepts (Robot, the *Skill concepts,
# GraspableEntity, PaintableEntity, GlueableEntity, ScrewableEntity, …) come from the system.

# ── Robots ─────────────────────────────────────────────────────────────────────────────────────
TransportRobot:
  parents: [Robot, MoveSkill, GrabSkill, StoreSkill]
  description: Mobile robot with an arm and a tray; carries parts between the stations
  properties:
    payload_kg: 20
    speed_mps: 1.0
PaintRobot:
  parents: [Robot, PaintSkill]
  description: Spray-painting robot in the paint shop
GlueArm:
  parents: [Robot, GlueSkill, GrabSkill]
  description: Arm at the workbench with a glue dispenser
ScrewArm:
  parents: [Robot, ScrewSkill, GrabSkill]
  description: Arm at the workbench with a screwdriver
Grabber:
  parents: [Robot, GrabSkill]
  description: Stationary arm that takes workpieces at the shipping station

# ── Parts and the workpiece ────────────────────────────────────────────────────────────────────
Part:
  # A building block of the workpiece. Warehouse parts are black; the paint robot changes that.
  # When attached: `attached_to` (the workpiece), `neighbour` (the part it was attached to),
  # `direction` (left/right/top/bottom of the neighbour), `method` (glue/screw), `grid_x`/`grid_y`.
  parents: [Object, GraspableEntity, StorableEntity, PaintableEntity, GlueableEntity, ScrewableEntity]
  synonyms: [part, parts, piece, pieces, Teil, Teile, Bauteil, Bauteile]
  properties:
    colour: black
    weight_kg: 0.2
    attached_to: null
    neighbour: null
    direction: null
    method: null
    grid_x: null
    grid_y: null
Ball:
  parents: [Part]
  synonyms: [ball, balls, sphere, Kugel, Kugeln, Ball]
  properties:
    shape: ball
Rectangle:
  parents: [Part]
  synonyms: [rectangle, rectangles, block, brick, cuboid, Rechteck, Rechtecke, Quader, Block]
  properties:
    shape: rectangle
Workpiece:
  # Grows on a grid like the game Snake: each new part sits left/right/top/bottom of the last one.
  # `last_part` is the snake's head, `head_x`/`head_y` its grid cell, `part_count` its length. The
  # one being built is the one on the workbench; blank ones wait in the warehouse.
  parents: [Object, GraspableEntity, StorableEntity, GlueableEntity, ScrewableEntity]
  synonyms: [workpiece, workpieces, product, Werkstück, Werkstücke]
  properties:
    weight_kg: 0.5
    last_part: null
    part_count: 0
    head_x: 0
    head_y: 0
