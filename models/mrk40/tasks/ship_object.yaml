# yaml-language-server: $schema=../../schema/task.schema.json
id: ship_object
description: >-
  Send a finished wristwatch to the shipping area (thesis Fig. 88); a gold finish is inspected for scratches first, and
  a failed inspection is reported to the worker instead of shipping.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      x:
        label: finished watch
        type: object
        concepts:
          - ObjectEntity
          - FinishedWristwatch
    sentences:
      en:
        - please bring the {x} to the shipment desk
        - you can send the {x} now
        - please send the {x} to the shipment desk
        - send the {x} to the customer
        - ship the {x}
        - the {x} is ready for shipping
      de:
        - schick {x} zum Versand
        - bitte bring {x} zum Versand
        - "{x} kann verschickt werden"
        - versende {x}
    next: gold
  gold:
    type: if
    condition: x is GoldFinish
    then: inspect
    else: ship
  inspect:
    type: call
    label: check for scratches
    task: inspect_object
    args:
      object: x
    next: ship
    on_error: inspection_failed
  inspection_failed:
    type: interaction
    say: The inspection of {x} failed, so it was not shipped. Please have a look at it.
    next: done
  ship:
    type: call
    task: move_object
    args:
      object: x
      target: location("Shipping")
    next: shipped
  shipped:
    type: interaction
    say: The {x} is at the shipping station.
    next: done
  done:
    type: end
