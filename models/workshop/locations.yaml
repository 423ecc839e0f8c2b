# yaml-language-server: $schema=../schema/locations.schema.json
# The virtual workshop of the voice study (thesis §8.1, Fig. 91): a warehouse with black parts, a
# paint shop, the workbench where the workpiece grows, and the shipping station. Metres on the map.
Warehouse:
  name: { en: Warehouse, de: Lager }
  number: 1
  position: [2, 10]
  synonyms: [warehouse, storage, store room, Lager, Lagerhalle]
PaintShop:
  name: { en: Paint shop, de: Lackiererei }
  number: 2
  position: [10, 12]
  synonyms: [paint shop, paint booth, painting station, Lackiererei, Lackierstation]
Workbench:
  name: { en: Workbench, de: Werkbank }
  number: 3
  position: [8, 4]
  synonyms: [workbench, bench, assembly, here, Werkbank, Arbeitstisch, hier]
Shipping:
  name: { en: Shipping, de: Versand }
  number: 4
  position: [16, 2]
  synonyms: [shipping, shipping station, customer, Versand, Versandstation]
