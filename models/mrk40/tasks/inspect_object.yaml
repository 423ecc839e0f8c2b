# yaml-language-server: $schema=../../schema/task.schema.json
id: inspect_object
description: >-
  Inspect an object, e.g. a gold finish for scratches (thesis Fig. 86). The object is taken to any location B where a
  robot can inspect (B is left open for the planner), inspected there and brought back; a defect is raised as an
  exception after the object is back, for the caller to handle.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      object:
        type: object
        concepts:
          - GraspableEntity
    sentences:
      en:
        - inspect the {object}
        - please check the {object} for scratches
        - can you inspect {object}
        - have the {object} inspected
        - check whether the {object} is flawless
      de:
        - prüfe {object}
        - bitte prüfe {object} auf Kratzer
        - kannst du {object} inspizieren
        - lass {object} prüfen
    next: locate
  locate:
    type: computation
    steps:
      - set: A
        value: object.location
      - set: defect
        value: "false"
    next: inspectable
  inspectable:
    type: if
    condition: object is InspectableEntity
    then: to_station
    else: not_inspectable
  not_inspectable:
    type: exception
    message: "{object} cannot be inspected."
  to_station:
    type: call
    label: bring the object to B
    task: move_object
    args:
      object: object
      target: $location_B
    next: hand_to_inspector
  hand_to_inspector:
    type: turnover
    next: inspect
  inspect:
    type: robot
    skill: inspect
    location: $location_B
    inputs:
      object: object
      for: "\"scratches\""
    next: hand_back
    "on":
      defect: note_defect
    timeout: 120
  note_defect:
    type: computation
    steps:
      - set: defect
        value: "true"
    next: hand_back
  hand_back:
    type: turnover
    next: back
  back:
    type: call
    label: bring the object back to A
    task: move_object
    args:
      object: object
      target: A
    next: verdict
  verdict:
    type: if
    condition: defect
    then: defect_found
    else: done
  defect_found:
    type: exception
    message: The inspection found a defect on {object}.
  done:
    type: end
