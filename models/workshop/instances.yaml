# yaml-language-server: $schema=../schema/instances.schema.json
# ABox of the virtual workshop (thesis §8.1): only black parts in the warehouse, six balls and six
# rectangles, and the empty workpiece on the workbench. Names and synonyms per language: a German
# worker hears and says "Kugel 1", the task receives `Ball 1`.

Ball 1:
  concepts: [Ball]
  name: { en: Ball 1, de: Kugel 1 }
  synonyms: { en: [black ball 1, sphere 1], de: [schwarze Kugel 1, Ball 1] }
  properties:
    location: Warehouse
    colour: black
Ball 2:
  concepts: [Ball]
  name: { en: Ball 2, de: Kugel 2 }
  synonyms: { en: [black ball 2, sphere 2], de: [schwarze Kugel 2, Ball 2] }
  properties:
    location: Warehouse
    colour: black
Ball 3:
  concepts: [Ball]
  name: { en: Ball 3, de: Kugel 3 }
  synonyms: { en: [black ball 3, sphere 3], de: [schwarze Kugel 3, Ball 3] }
  properties:
    location: Warehouse
    colour: black
Ball 4:
  concepts: [Ball]
  name: { en: Ball 4, de: Kugel 4 }
  synonyms: { en: [black ball 4, sphere 4], de: [schwarze Kugel 4, Ball 4] }
  properties:
    location: Warehouse
    colour: black
Ball 5:
  concepts: [Ball]
  name: { en: Ball 5, de: Kugel 5 }
  synonyms: { en: [black ball 5, sphere 5], de: [schwarze Kugel 5, Ball 5] }
  properties:
    location: Warehouse
    colour: black
Ball 6:
  concepts: [Ball]
  name: { en: Ball 6, de: Kugel 6 }
  synonyms: { en: [black ball 6, sphere 6], de: [schwarze Kugel 6, Ball 6] }
  properties:
    location: Warehouse
    colour: black
Rectangle 1:
  concepts: [Rectangle]
  name: { en: Rectangle 1, de: Rechteck 1 }
  synonyms: { en: [black rectangle 1, block 1], de: [schwarzes Rechteck 1, Block 1, Quader 1] }
  properties:
    location: Warehouse
    colour: black
Rectangle 2:
  concepts: [Rectangle]
  name: { en: Rectangle 2, de: Rechteck 2 }
  synonyms: { en: [black rectangle 2, block 2], de: [schwarzes Rechteck 2, Block 2, Quader 2] }
  properties:
    location: Warehouse
    colour: black
Rectangle 3:
  concepts: [Rectangle]
  name: { en: Rectangle 3, de: Rechteck 3 }
  synonyms: { en: [black rectangle 3, block 3], de: [schwarzes Rechteck 3, Block 3, Quader 3] }
  properties:
    location: Warehouse
    colour: black
Rectangle 4:
  concepts: [Rectangle]
  name: { en: Rectangle 4, de: Rechteck 4 }
  synonyms: { en: [black rectangle 4, block 4], de: [schwarzes Rechteck 4, Block 4, Quader 4] }
  properties:
    location: Warehouse
    colour: black
Rectangle 5:
  concepts: [Rectangle]
  name: { en: Rectangle 5, de: Rechteck 5 }
  synonyms: { en: [black rectangle 5, block 5], de: [schwarzes Rechteck 5, Block 5, Quader 5] }
  properties:
    location: Warehouse
    colour: black
Rectangle 6:
  concepts: [Rectangle]
  name: { en: Rectangle 6, de: Rechteck 6 }
  synonyms: { en: [black rectangle 6, block 6], de: [schwarzes Rechteck 6, Block 6, Quader 6] }
  properties:
    location: Warehouse
    colour: black
Workpiece:
  concepts: [Workpiece]
  name: { en: Workpiece, de: Werkstück }
  synonyms: { en: [the workpiece, my workpiece], de: [das Werkstück, mein Werkstück] }
  properties:
    location: Workbench
    part_count: 0
    head_x: 0
    head_y: 0
