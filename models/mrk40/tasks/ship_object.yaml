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
        - ship {x} to the customer
        - please get the {x} shipped
        - could you ship the {x} now
        - send {x} off
        - send the {x} to shipping
        - take the {x} to the shipping area
        - bring the {x} to shipping
        - the {x} is finished, send it out
        - the {x} is done and can go out
        - get the {x} ready for dispatch
        - dispatch the {x}
        - please dispatch the {x} to the customer
        - move the {x} to the shipping station
        - the {x} can be shipped
        - "{x} is ready to ship"
        - pack up the {x} and send it
        - I'm done with the {x}, please ship it
        - can you send off the {x}
        - deliver the {x} to the customer
        - the {x} goes to shipping now
        - send out the finished {x}
      de:
        - schick {x} zum Versand
        - bitte bring {x} zum Versand
        - "{x} kann verschickt werden"
        - versende {x}
        - verschicke {x}
        - bitte verschick {x}
        - schicken Sie {x} an den Kunden
        - kannst du {x} an den Kunden versenden
        - könnten Sie {x} bitte verschicken
        - "{x} ist fertig und kann raus"
        - "{x} ist versandbereit"
        - "{x} ist fertig zum Versand"
        - bring {x} in den Versand
        - bringen Sie {x} bitte zur Versandstation
        - "{x} soll verschickt werden"
        - "{x} geht jetzt in den Versand"
        - schick {x} an den Kunden
        - ich bin mit {x} fertig, bitte versenden
        - schick {x} raus
        - liefere {x} an den Kunden aus
        - bitte {x} zum Versand bringen
        - versende bitte {x} an den Kunden
        - kannst du {x} zum Versandbereich bringen
        - "{x} kann jetzt raus zum Kunden"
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
