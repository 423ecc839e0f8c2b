# yaml-language-server: $schema=../../schema/task.schema.json
id: attach_part
description: >-
  Glue or screw a part to the workpiece at the workbench (thesis §8.1). The workpiece grows on a grid like the game
  Snake: the new part goes to the left, right, top or bottom of the part added last. The first part starts the grid at
  0,0, so it needs no direction (its direction stays empty); every later part does: its path reads the direction, so
  without one the task cannot be simulated and the dialogue asks for it before any robot moves. The part is fetched
  first if it is not on the workbench yet; a grid cell already taken is refused before any robot moves. Afterwards the
  part records attached_to, neighbour, direction, method, grid_x and grid_y and rides along with the workpiece (its
  location is the workpiece).
nodes:
  start:
    type: entry
    callable: true
    parameters:
      part:
        type: object
        concepts:
          - Part
      direction:
        type: enum
        values:
          - left
          - right
          - top
          - bottom
        optional: true
      method:
        type: enum
        values:
          - glue
          - screw
    sentences:
      en:
        - "{method} the {part} to the {direction} of the workpiece"
        - "{method} the {part} on the {direction}"
        - attach the {part} on the {direction} with {method}
        - put the {part} on the {direction} and {method} it
        - "{method} the {part} {direction} of the last part"
        - please {method} {part} to the {direction}
        - attach {part} to the {direction} of the last part using {method}
        - add the {part} on the {direction} side with {method}
        - "{method} {part} onto the {direction} of the workpiece"
        - fix the {part} to the {direction} with {method}
        - I want the {part} on the {direction}, use {method}
        - connect the {part} on the {direction} by {method}
      de:
        - befestige {part} {direction} mit {method}
        - "{method} {part} auf die Seite {direction}"
        - bitte {part} nach {direction} mit {method} anbringen
        - setze {part} {direction} an und nutze {method}
        - häng {part} {direction} an das Werkstück mit {method}
        - verbinde {part} {direction} mit {method}
        - mach {part} {direction} dran mit {method}
        - "{part} soll nach {direction} mit {method} befestigt werden"
        - bring {part} {direction} vom letzten Teil mit {method} an
        - füge {part} {direction} hinzu mit {method}
    next: workpiece
  workpiece:
    type: computation
    label: which workpiece, and is the part still free?
    steps:
      - find: wp
        concepts:
          - Workpiece
        where:
          location: location("Workbench")
    next: free
    not_found: no_workpiece
  no_workpiece:
    type: exception
    message: There is no workpiece on the workbench to attach the {part} to.
  free:
    type: if
    condition: part.attached_to == null
    then: first
    else: taken_part
  taken_part:
    type: exception
    message: The {part} is already attached to {part.attached_to}.
  first:
    type: if
    condition: wp.part_count == 0
    then: origin
    else: left
  origin:
    type: computation
    label: the first part starts the grid
    steps:
      - set: nx
        value: "0"
      - set: ny
        value: "0"
      - set: dir
        value: "null"
    next: fetch_check
  left:
    type: if
    condition: direction == "left"
    then: go_left
    else: right
  go_left:
    type: computation
    steps:
      - set: nx
        value: wp.head_x - 1
      - set: ny
        value: wp.head_y
      - set: dir
        value: direction
    next: cell_check
  right:
    type: if
    condition: direction == "right"
    then: go_right
    else: top
  go_right:
    type: computation
    steps:
      - set: nx
        value: wp.head_x + 1
      - set: ny
        value: wp.head_y
      - set: dir
        value: direction
    next: cell_check
  top:
    type: if
    condition: direction == "top"
    then: go_top
    else: go_bottom
  go_top:
    type: computation
    steps:
      - set: nx
        value: wp.head_x
      - set: ny
        value: wp.head_y + 1
      - set: dir
        value: direction
    next: cell_check
  go_bottom:
    type: computation
    steps:
      - set: nx
        value: wp.head_x
      - set: ny
        value: wp.head_y - 1
      - set: dir
        value: direction
    next: cell_check
  cell_check:
    type: computation
    label: is the grid cell free?
    steps:
      - find: clash
        concepts:
          - Part
        where:
          attached_to: wp
          grid_x: nx
          grid_y: ny
    next: occupied
    not_found: fetch_check
  occupied:
    type: exception
    message: There is already a part {direction} of {wp.last_part} (cell {nx}, {ny}).
  fetch_check:
    type: if
    condition: part.location == location("Workbench")
    then: to_arm
    else: fetch
  fetch:
    type: call
    task: move_part
    args:
      object: part
      target: location("Workbench")
    next: to_arm
  to_arm:
    type: turnover
    label: the glue or screw arm takes over
    next: how
  how:
    type: if
    condition: method == "glue"
    then: glue
    else: screw
  glue:
    type: robot
    skill: glue
    location: Workbench
    inputs:
      object: part
      to: wp
    next: record
  screw:
    type: robot
    skill: screw
    location: Workbench
    inputs:
      object: part
      to: wp
    next: record
  record:
    type: computation
    label: remember where the part sits
    steps:
      - write: neighbour
        of: part
        value: wp.last_part
      - write: attached_to
        of: part
        value: wp
      - write: direction
        of: part
        value: dir
      - write: method
        of: part
        value: method
      - write: grid_x
        of: part
        value: nx
      - write: grid_y
        of: part
        value: ny
      - write: location
        of: part
        value: wp
      - write: last_part
        of: wp
        value: part
      - write: head_x
        of: wp
        value: nx
      - write: head_y
        of: wp
        value: ny
      - write: part_count
        of: wp
        value: wp.part_count + 1
    next: tell
  tell:
    type: interaction
    say: The {part} is now part of the {wp}.
    next: done
  done:
    type: end
