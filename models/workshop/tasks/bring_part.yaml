# yaml-language-server: $schema=../../schema/task.schema.json
id: bring_part
description: Bring a part from wherever it is (usually the warehouse) to the workbench (thesis §8.1).
nodes:
  start:
    type: entry
    callable: true
    parameters:
      part:
        type: object
        concepts:
          - Part
    sentences:
      en:
        - bring me the {part}
        - bring the {part} to the workbench
        - please bring {part} to the workbench
        - I need the {part}
        - fetch the {part} from the warehouse
        - get me the {part}
        - can you bring me the {part}
        - put the {part} on the workbench
        - I need a {part} on the workbench
        - could you fetch the {part} please
        - take the {part} to the bench
        - deliver the {part} to the workbench
      de:
        - bring mir {part}
        - bitte bring {part} zur Werkbank
        - ich brauche {part}
        - hol {part} aus dem Lager
        - hol mir {part}
        - kannst du mir {part} bringen
        - leg {part} auf die Werkbank
        - bring {part} an die Werkbank
        - ich brauche {part} auf der Werkbank
        - bringen Sie mir bitte {part}
        - gib mir {part}
    next: locate
  locate:
    type: computation
    steps:
      - set: A
        value: part.location
    next: already_here
  already_here:
    type: if
    condition: A == location("Workbench")
    then: tell_here
    else: bring
  tell_here:
    type: interaction
    say: The {part} is already on the workbench.
    next: done
  bring:
    type: call
    task: move_part
    args:
      object: part
      target: location("Workbench")
    next: arrived
  arrived:
    type: interaction
    say: The {part} is on the workbench.
    next: done
  done:
    type: end
