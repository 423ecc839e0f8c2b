# yaml-language-server: $schema=../schema/locations.schema.json
# MRK4.0 innovation laboratory (thesis §7.1, Fig. 72). Numbers are the map's; the drone may fly
# only in the yellow area, locations 1–4 (zone `drone_zone`). Positions are metres on the map.
Storage:
  name: { en: Storage, de: Lager }
  number: 1
  position: [2, 12]
  zones: [drone_zone]
  synonyms: [storage shelf, warehouse, Lager, Regal]
YuMiCell:
  name: { en: YuMi cell, de: YuMi-Zelle }
  number: 2
  position: [9, 13]
  zones: [drone_zone]
  synonyms: [YuMi, YuMi-Zelle]
KukaCell:
  name: { en: Kuka cell, de: Kuka-Zelle }
  number: 3
  position: [14, 9]
  zones: [drone_zone]
  synonyms: [Kuka, Kuka-Zelle]
Workplace:
  name: { en: Workplace, de: Arbeitsplatz }
  number: 4
  position: [8, 6]
  zones: [drone_zone]
  synonyms: [workplace, my workplace, my desk, here, Arbeitsplatz, mein Arbeitsplatz, hier]
Shipping:
  name: { en: Shipping, de: Versand }
  number: 5
  position: [18, 2]
  synonyms: [shipping, shipment desk, shipping station, Versand, Versandstation]
