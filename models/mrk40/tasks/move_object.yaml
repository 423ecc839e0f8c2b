# yaml-language-server: $schema=../../schema/task.schema.json
id: move_object
description: >-
  Move an object to a target location (thesis Fig. 87). Either one robot does everything (way 1), or several cooperate:
  a grabber loads at A (stationary there, or driving there), a transporter carries the object from A to the target, and
  a grabber unloads there (stationary or driving). The driving grabber and the transporter can also approach A in
  parallel (the improvement the thesis mentions but leaves out of its figure).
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
    label: where is the object?
    steps:
      - set: A
        value: object.location
    next: already_there
  already_there:
    type: if
    condition: A == target
    then: done
    else: ways
  ways:
    type: selector
    label: one robot or several
    branches:
      - one_go
      - load_ways
    next: done
  one_go:
    type: robot
    label: drive to the object
    skill: move
    location: $A
    next: one_grab
  one_grab:
    type: robot
    skill: grab
    location: $A
    inputs:
      object: object
    next: one_store
  one_store:
    type: robot
    skill: store
    location: $A
    inputs:
      object: object
    next: one_drive
  one_drive:
    type: robot
    skill: move
    location: $target
    next: one_unload
  one_unload:
    type: robot
    label: unload at the target
    skill: grab
    location: $target
    inputs:
      object: object
    next: done
  load_ways:
    type: selector
    label: who loads at A?
    branches:
      - load_local
      - load_mobile
    next: handover_load
  load_local:
    type: robot
    label: stationary grabber at A
    skill: grab
    location: $A
    inputs:
      object: object
    next: handover_load
  load_mobile:
    type: selector
    label: mobile grabber, alone or beside the transporter
    branches:
      - load_mobile_go
      - approach_together
    next: handover_load
  load_mobile_go:
    type: robot
    skill: move
    location: $A
    next: load_mobile_grab
  load_mobile_grab:
    type: robot
    skill: grab
    location: $A
    inputs:
      object: object
    next: handover_load
  approach_together:
    type: parallel
    label: grabber and transporter drive to A at once
    branches:
      - together_grabber_go
      - together_transporter_go
    next: together_grab
  together_grabber_go:
    type: robot
    skill: move
    location: $A
    next: together_grab
  together_transporter_go:
    type: robot
    skill: move
    location: $A
    next: together_grab
  together_grab:
    type: robot
    skill: grab
    location: $A
    inputs:
      object: object
    next: handover_load
  handover_load:
    type: turnover
    next: transport_go
  transport_go:
    type: robot
    label: transporter comes to A
    skill: move
    location: $A
    next: transport_store
  transport_store:
    type: robot
    skill: store
    location: $A
    inputs:
      object: object
    next: transport_drive
  transport_drive:
    type: robot
    skill: move
    location: $target
    next: handover_unload
    "on":
      navigation_error: blocked_route
  blocked_route:
    type: exception
    message: The way to {target} is blocked, please check the route.
  handover_unload:
    type: turnover
    next: unload_ways
  unload_ways:
    type: selector
    label: who unloads at the target?
    branches:
      - unload_local
      - unload_mobile_go
    next: done
  unload_local:
    type: robot
    label: stationary grabber at the target
    skill: grab
    location: $target
    inputs:
      object: object
    next: done
  unload_mobile_go:
    type: robot
    skill: move
    location: $target
    next: unload_mobile_grab
  unload_mobile_grab:
    type: robot
    skill: grab
    location: $target
    inputs:
      object: object
    next: done
  done:
    type: end
