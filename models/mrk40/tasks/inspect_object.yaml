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
        - check the {object}
        - please inspect the {object}
        - could you check {object} for scratches
        - look at the {object} for defects
        - examine the {object}
        - have a look at the {object}
        - is the {object} scratched
        - does the {object} have any scratches
        - check if the {object} is damaged
        - run an inspection on the {object}
        - I want the {object} checked
        - the {object} needs to be inspected
        - inspect {object} for scratches please
        - can you have the {object} checked for defects
        - take a look at the {object} and check it
        - test the {object} for flaws
        - make sure the {object} has no scratches
        - quality check the {object}
        - please do a quality check on {object}
        - I think the {object} is scratched, can you check
      de:
        - prüfe {object}
        - bitte prüfe {object} auf Kratzer
        - kannst du {object} inspizieren
        - lass {object} prüfen
        - prüf {object}
        - überprüfe {object}
        - bitte überprüf {object} auf Schäden
        - inspiziere {object}
        - kontrolliere {object}
        - kontrollier bitte {object} auf Kratzer
        - könnten Sie {object} prüfen
        - prüfen Sie bitte {object}
        - schau dir {object} mal an
        - hat {object} Kratzer
        - ist {object} zerkratzt
        - ist {object} in Ordnung
        - check mal {object}
        - "{object} muss geprüft werden"
        - "{object} soll auf Kratzer untersucht werden"
        - untersuche {object} auf Fehler
        - ich möchte {object} prüfen lassen
        - bitte {object} auf Kratzer kontrollieren
        - kannst du nachsehen ob {object} Kratzer hat
        - mach eine Sichtprüfung von {object}
        - lass bitte {object} inspizieren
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
