# yaml-language-server: $schema=../schema/robots.schema.json
# The fleet of the virtual workshop (thesis §8.1). Durations in seconds (runtime costs).
Transporter:
  concepts: [TransportRobot]
  name: Transporter
  synonyms: [transport robot, transporter, Transportroboter]
  location: Warehouse
  locations: ['*']
  properties:
    durations: { grab: 10, store: 5, move_per_m: 1.0 }
Painter:
  concepts: [PaintRobot]
  name: Paint robot
  synonyms: [paint robot, painter, Lackierroboter]
  location: PaintShop
  locations: [PaintShop]
  properties:
    durations: { paint: 20 }
GlueArm:
  concepts: [GlueArm]
  name: Glue arm
  synonyms: [glue robot, KlebeRoboter]
  location: Workbench
  locations: [Workbench]
  properties:
    durations: { glue: 15, grab: 8 }
ScrewArm:
  concepts: [ScrewArm]
  name: Screw arm
  synonyms: [screw robot, Schraubroboter]
  location: Workbench
  locations: [Workbench]
  properties:
    durations: { screw: 15, grab: 8 }
ShippingArm:
  concepts: [Grabber]
  name: Shipping arm
  synonyms: [shipping robot, Versandroboter]
  location: Shipping
  locations: [Shipping]
  properties:
    durations: { grab: 8 }
