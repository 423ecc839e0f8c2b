# yaml-language-server: $schema=../../schema/task.schema.json
id: move_part
description: >-
  Carry a part (or the workpiece) to a station: the transport robot drives to it, picks it up onto its tray, drives to
  the target, and there it or a stationary arm of that station unloads it.
nodes:
  start:
    type: entry
    parameters:
      object:
        type: object
        concepts:
          - GraspableEntity
          - StorableEntity
      target:
        label: target location
        type: location
    next: locate
  locate:
    type: computation
    steps:
      - set: A
        value: object.location
    next: already_there
  already_there:
    type: if
    condition: A == target
    then: done
    else: go
  go:
    type: robot
    label: drive to the object
    skill: move
    location: $A
    next: pick
  pick:
    type: robot
    skill: grab
    location: $A
    inputs:
      object: object
    next: load
  load:
    type: robot
    skill: store
    location: $A
    inputs:
      object: object
    next: drive
  drive:
    type: robot
    skill: move
    location: $target
    next: handover
    "on":
      navigation_error: blocked_route
  blocked_route:
    type: exception
    message: The way to {target} is blocked, please check the route.
  handover:
    type: turnover
    label: the transporter or a stationary arm unloads
    next: unload
  unload:
    type: robot
    skill: grab
    location: $target
    inputs:
      object: object
    next: done
  done:
    type: end
