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
        - could you bring me the {object} please
        - would you fetch me the {object}
        - get me the {object}
        - bring the {object} over here
        - bring the {object} to my workplace
        - I'd like the {object}
        - I would like to have the {object}
        - can I have the {object}
        - can you bring the {object} to my desk
        - please get the {object} from the storage
        - fetch the {object} from the warehouse for me
        - the {object} please
        - I'm missing the {object}
        - I still need the {object} here
        - pass me the {object}
        - give me the {object}
        - grab me a {object}
        - I want the {object} at my station
        - the {object} should be brought to me
        - go get the {object}
        - could I get a {object}
        - please deliver the {object} to my workplace
      de:
        - bring mir {object}
        - bitte bring mir {object}
        - ich brauche {object}
        - hol mir {object}
        - kannst du mir {object} bringen
        - gib mir {object}
        - bring mir bitte den {object}
        - bringen Sie mir bitte {object}
        - könnten Sie mir {object} bringen
        - kannst du mir bitte die {object} holen
        - hol mir mal das {object}
        - holen Sie mir {object} aus dem Lager
        - ich bräuchte {object}
        - ich hätte gern {object}
        - ich möchte {object} haben
        - ich benötige {object} an meinem Arbeitsplatz
        - mir fehlt noch {object}
        - gib mir mal {object}
        - geben Sie mir bitte {object}
        - reich mir {object}
        - besorg mir {object}
        - würdest du mir {object} bringen
        - "{object} bitte zu mir"
        - bring {object} an meinen Arbeitsplatz
        - ich brauche noch den {object} hier
        - kann ich {object} haben
        - bitte {object} aus dem Lager holen
        - hast du {object} für mich
        - liefere {object} an meinen Platz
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
