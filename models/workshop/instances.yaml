# yaml-language-server: $schema=../schema/instances.schema.json
# ABox of the virtual workshop (thesis §8.1): only black parts in the warehouse, nine balls and nine
# rectangles, the workpiece on the workbench and blank workpiece carriers in the warehouse (a shipped
# workpiece is replaced by the next blank one, see tasks/ship_workpiece.yaml). Names per language: a
# German worker hears and says "Kugel 1", the task receives `Ball 1`. Colours are not part of any
# name: "the black ball 1", "the red one" are descriptions the dialogue checks against the live KB,
# so a painted ball no longer answers to "black ball 1". Every workpiece answers to "the workpiece":
# the dialogue takes the one being built (on the workbench, or the one last talked about).

Ball 1:
  concepts: [Ball]
  name: { en: Ball 1, de: Kugel 1 }
  synonyms: { en: [sphere 1], de: [Ball 1] }
  properties:
    location: Warehouse

Ball 2:
  concepts: [Ball]
  name: { en: Ball 2, de: Kugel 2 }
  synonyms: { en: [sphere 2], de: [Ball 2] }
  properties:
    location: Warehouse

Ball 3:
  concepts: [Ball]
  name: { en: Ball 3, de: Kugel 3 }
  synonyms: { en: [sphere 3], de: [Ball 3] }
  properties:
    location: Warehouse

Ball 4:
  concepts: [Ball]
  name: { en: Ball 4, de: Kugel 4 }
  synonyms: { en: [sphere 4], de: [Ball 4] }
  properties:
    location: Warehouse

Ball 5:
  concepts: [Ball]
  name: { en: Ball 5, de: Kugel 5 }
  synonyms: { en: [sphere 5], de: [Ball 5] }
  properties:
    location: Warehouse

Ball 6:
  concepts: [Ball]
  name: { en: Ball 6, de: Kugel 6 }
  synonyms: { en: [sphere 6], de: [Ball 6] }
  properties:
    location: Warehouse

Ball 7:
  concepts: [Ball]
  name: { en: Ball 7, de: Kugel 7 }
  synonyms: { en: [sphere 7], de: [Ball 7] }
  properties:
    location: Warehouse

Ball 8:
  concepts: [Ball]
  name: { en: Ball 8, de: Kugel 8 }
  synonyms: { en: [sphere 8], de: [Ball 8] }
  properties:
    location: Warehouse

Ball 9:
  concepts: [Ball]
  name: { en: Ball 9, de: Kugel 9 }
  synonyms: { en: [sphere 9], de: [Ball 9] }
  properties:
    location: Warehouse

Rectangle 1:
  concepts: [Rectangle]
  name: { en: Rectangle 1, de: Rechteck 1 }
  synonyms: { en: [block 1], de: [Block 1, Quader 1] }
  properties:
    location: Warehouse

Rectangle 2:
  concepts: [Rectangle]
  name: { en: Rectangle 2, de: Rechteck 2 }
  synonyms: { en: [block 2], de: [Block 2, Quader 2] }
  properties:
    location: Warehouse

Rectangle 3:
  concepts: [Rectangle]
  name: { en: Rectangle 3, de: Rechteck 3 }
  synonyms: { en: [block 3], de: [Block 3, Quader 3] }
  properties:
    location: Warehouse

Rectangle 4:
  concepts: [Rectangle]
  name: { en: Rectangle 4, de: Rechteck 4 }
  synonyms: { en: [block 4], de: [Block 4, Quader 4] }
  properties:
    location: Warehouse

Rectangle 5:
  concepts: [Rectangle]
  name: { en: Rectangle 5, de: Rechteck 5 }
  synonyms: { en: [block 5], de: [Block 5, Quader 5] }
  properties:
    location: Warehouse

Rectangle 6:
  concepts: [Rectangle]
  name: { en: Rectangle 6, de: Rechteck 6 }
  synonyms: { en: [block 6], de: [Block 6, Quader 6] }
  properties:
    location: Warehouse

Rectangle 7:
  concepts: [Rectangle]
  name: { en: Rectangle 7, de: Rechteck 7 }
  synonyms: { en: [block 7], de: [Block 7, Quader 7] }
  properties:
    location: Warehouse

Rectangle 8:
  concepts: [Rectangle]
  name: { en: Rectangle 8, de: Rechteck 8 }
  synonyms: { en: [block 8], de: [Block 8, Quader 8] }
  properties:
    location: Warehouse

Rectangle 9:
  concepts: [Rectangle]
  name: { en: Rectangle 9, de: Rechteck 9 }
  synonyms: { en: [block 9], de: [Block 9, Quader 9] }
  properties:
    location: Warehouse

Workpiece 1:
  concepts: [Workpiece]
  name: { en: Workpiece 1, de: Werkstück 1 }
  synonyms: { en: [workpiece, the workpiece, my workpiece, product], de: [Werkstück, das Werkstück, mein Werkstück] }
  properties:
    location: Workbench

Workpiece 2:
  concepts: [Workpiece]
  name: { en: Workpiece 2, de: Werkstück 2 }
  synonyms: { en: [workpiece, the workpiece, my workpiece, product], de: [Werkstück, das Werkstück, mein Werkstück] }
  properties:
    location: Warehouse

Workpiece 3:
  concepts: [Workpiece]
  name: { en: Workpiece 3, de: Werkstück 3 }
  synonyms: { en: [workpiece, the workpiece, my workpiece, product], de: [Werkstück, das Werkstück, mein Werkstück] }
  properties:
    location: Warehouse

Workpiece 4:
  concepts: [Workpiece]
  name: { en: Workpiece 4, de: Werkstück 4 }
  synonyms: { en: [workpiece, the workpiece, my workpiece, product], de: [Werkstück, das Werkstück, mein Werkstück] }
  properties:
    location: Warehouse
