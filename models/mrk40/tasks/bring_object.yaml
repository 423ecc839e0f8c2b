# yaml-language-server: $schema=../../schema/task.schema.json
id: bring_object
description: >-
  Bring an object from the storage to the worker's workplace (thesis Fig. 89). The few nodes around the move catch what
  the worker could get wrong: the object is already here, or it is not in stock.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      object:
        type: object
        concepts:
          - GraspableEntity
          - StorableEntity
    sentences:
      en:
        - please bring me the {object}
        - bring me {object}
        - I need a {object}
        - I need the {object}
        - can you get me the {object}
        - fetch the {object}
        - supply me with a {object}
        - hand me the {object}
      de:
        - bring mir {object}
        - bitte bring mir {object}
        - ich brauche {object}
        - hol mir {object}
        - kannst du mir {object} bringen
        - gib mir {object}
    next: locate
  locate:
    type: computation
    steps:
      - set: A
        value: object.location
    next: already_here
  already_here:
    type: if
    condition: A == location("Workplace")
    then: tell_here
    else: in_stock
  tell_here:
    type: interaction
    say: The {object} is already at your workplace.
    next: done
  in_stock:
    type: if
    condition: A == location("Storage")
    then: announce
    else: out_of_stock
  out_of_stock:
    type: exception
    message: The {object} is not in stock, it is at {A}.
  announce:
    type: interaction
    say: I am bringing you the {object}.
    next: bring
  bring:
    type: call
    task: move_object
    args:
      object: object
      target: location("Workplace")
    next: arrived
  arrived:
    type: interaction
    say: The {object} is at your workplace.
    next: done
  done:
    type: end
