# yaml-language-server: $schema=../schema/robots.schema.json
# The seven robots of thesis Table 4 with exactly those skills and locations. `@drone_zone` is
# locations 1–4. Durations are the robots' own estimates in seconds, used for runtime costs.
MobiPick:
  concepts: [MobiPick]
  name: MobiPick
  location: Storage
  locations: ['*']
  properties:
    manufacturer: DFKI
    durations: { grab: 20, store: 10, place: 15, move_per_m: 1.0 }
YuMi:
  concepts: [YuMi]
  name: YuMi
  location: YuMiCell
  locations: [YuMiCell]
  properties:
    manufacturer: ABB
    durations: { glue: 45, inspect: 30 }
Mavic2:
  concepts: [Mavic2]
  name: DJI Mavic 2
  synonyms: [drone, Mavic, Drohne]
  location: Storage
  locations: ['@drone_zone']
  properties:
    manufacturer: DJI
    durations: { grab: 8, store: 4, move_per_m: 0.25 }
Sawyer:
  concepts: [Sawyer]
  name: Sawyer
  location: Shipping
  locations: [Shipping]
  properties:
    manufacturer: Rethink Robotics
    durations: { grab: 12 }
Kuka:
  concepts: [Kuka]
  name: Kuka
  location: KukaCell
  locations: [KukaCell]
  properties:
    manufacturer: KUKA
    durations: { inspect: 25 }
MiR_Toolbox:
  concepts: [MiR_Toolbox]
  name: MiR with toolbox
  synonyms: [MiR, toolbox robot]
  location: Storage
  locations: ['*']
  properties:
    manufacturer: DFKI
    durations: { store: 5, move_per_m: 1.0 }
Baxter:
  concepts: [Baxter_Mobile]
  name: Baxter with Mobility Base
  synonyms: [Baxter]
  location: Workplace
  locations: ['*']
  properties:
    manufacturer: Rethink Robotics
    durations: { grab: 15, move_per_m: 1.25 }
