# yaml-language-server: $schema=../../schema/task.schema.json
id: ship_workpiece
description: >-
  Send the finished workpiece to the customer via the shipping station (thesis §8.1), then put the next blank workpiece
  from the warehouse on the workbench, so that the next construction starts on a new one.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      workpiece:
        type: object
        concepts:
          - Workpiece
    sentences:
      en:
        - ship the {workpiece}
        - send the {workpiece} to the customer
        - the {workpiece} is finished, ship it
        - bring the {workpiece} to shipping
        - please ship {workpiece}
        - take the {workpiece} to the shipping station
        - send {workpiece} off
        - the {workpiece} is ready for shipping
        - deliver the {workpiece} to the customer
        - dispatch the {workpiece}
      de:
        - verschicke {workpiece}
        - schick {workpiece} zum Kunden
        - bring {workpiece} zum Versand
        - "{workpiece} ist fertig, bitte verschicken"
        - versende {workpiece}
        - bitte schick {workpiece} an den Kunden
        - "{workpiece} kann verschickt werden"
        - bringen Sie {workpiece} zur Versandstation
        - schick {workpiece} raus
        - liefere {workpiece} an den Kunden aus
    next: empty
  empty:
    type: computation
    label: does the workpiece have a part?
    steps:
      - find: some_part
        concepts:
          - Part
        where:
          attached_to: workpiece
    next: ship
    not_found: nothing
  nothing:
    type: exception
    message: The {workpiece} has no parts yet, there is nothing to ship.
  ship:
    type: call
    task: move_part
    args:
      object: workpiece
      target: location("Shipping")
    next: shipped
  shipped:
    type: interaction
    say: The {workpiece} is on its way to the customer.
    next: next_blank
  next_blank:
    type: computation
    label: a blank workpiece for the next construction
    steps:
      - find: blank
        concepts:
          - Workpiece
        where:
          location: location("Warehouse")
          part_count: "0"
    next: fetch_blank
    not_found: no_blank
  no_blank:
    type: interaction
    say: There is no blank workpiece left in the warehouse.
    next: done
  fetch_blank:
    type: call
    task: move_part
    args:
      object: blank
      target: location("Workbench")
    next: new_one
  new_one:
    type: interaction
    say: The {blank} is on the workbench for the next construction.
    next: done
  done:
    type: end
