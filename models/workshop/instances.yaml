# yaml-language-server: $schema=../schema/instances.schema.json
# ABox of the virtual workshop (thesis §8.1): only black parts in the warehouse, six balls and six
# rectangles, and the empty workpiece on the workbench.

Ball 1:
  concepts: [Ball]
  synonyms: [ball 1, black ball 1, Kugel 1, schwarze Kugel 1]
  properties:
    location: Warehouse
    colour: black
Ball 2:
  concepts: [Ball]
  synonyms: [ball 2, black ball 2, Kugel 2, schwarze Kugel 2]
  properties:
    location: Warehouse
    colour: black
Ball 3:
  concepts: [Ball]
  synonyms: [ball 3, black ball 3, Kugel 3, schwarze Kugel 3]
  properties:
    location: Warehouse
    colour: black
Ball 4:
  concepts: [Ball]
  synonyms: [ball 4, black ball 4, Kugel 4, schwarze Kugel 4]
  properties:
    location: Warehouse
    colour: black
Ball 5:
  concepts: [Ball]
  synonyms: [ball 5, black ball 5, Kugel 5, schwarze Kugel 5]
  properties:
    location: Warehouse
    colour: black
Ball 6:
  concepts: [Ball]
  synonyms: [ball 6, black ball 6, Kugel 6, schwarze Kugel 6]
  properties:
    location: Warehouse
    colour: black
Rectangle 1:
  concepts: [Rectangle]
  synonyms: [rectangle 1, black rectangle 1, block 1, Rechteck 1, schwarzes Rechteck 1]
  properties:
    location: Warehouse
    colour: black
Rectangle 2:
  concepts: [Rectangle]
  synonyms: [rectangle 2, black rectangle 2, block 2, Rechteck 2, schwarzes Rechteck 2]
  properties:
    location: Warehouse
    colour: black
Rectangle 3:
  concepts: [Rectangle]
  synonyms: [rectangle 3, black rectangle 3, block 3, Rechteck 3, schwarzes Rechteck 3]
  properties:
    location: Warehouse
    colour: black
Rectangle 4:
  concepts: [Rectangle]
  synonyms: [rectangle 4, black rectangle 4, block 4, Rechteck 4, schwarzes Rechteck 4]
  properties:
    location: Warehouse
    colour: black
Rectangle 5:
  concepts: [Rectangle]
  synonyms: [rectangle 5, black rectangle 5, block 5, Rechteck 5, schwarzes Rechteck 5]
  properties:
    location: Warehouse
    colour: black
Rectangle 6:
  concepts: [Rectangle]
  synonyms: [rectangle 6, black rectangle 6, block 6, Rechteck 6, schwarzes Rechteck 6]
  properties:
    location: Warehouse
    colour: black
Workpiece:
  concepts: [Workpiece]
  synonyms: [workpiece, the workpiece, Werkstück]
  properties:
    location: Workbench
    part_count: 0
    head_x: 0
    head_y: 0
