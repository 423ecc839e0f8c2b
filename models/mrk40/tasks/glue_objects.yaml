# yaml-language-server: $schema=../../schema/task.schema.json
id: glue_objects
description: >-
  Glue a part to the current workpiece (thesis §7.5 step 5). Part and workpiece travel to a gluing station G at the same
  time (G is left open for the planner: wherever a robot can glue), are glued there and the workpiece comes back.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      part:
        type: object
        concepts:
          - GlueableEntity
          - GraspableEntity
      workpiece:
        type: object
        concepts:
          - GlueableEntity
          - GraspableEntity
    sentences:
      en:
        - glue the {part} to the {workpiece}
        - glue a {part} to my current workpiece {workpiece}
        - please glue {part} onto {workpiece}
        - attach the {part} to the {workpiece} with glue
      de:
        - klebe {part} an {workpiece}
        - bitte klebe {part} auf {workpiece}
        - kleb {part} an {workpiece}
    next: remember
  remember:
    type: computation
    steps:
      - set: home
        value: workpiece.location
    next: fits
  fits:
    type: if
    condition: >-
      part.glass_diameter_mm == null or workpiece.clockwork_diameter_mm == null or part.glass_diameter_mm >=
      workpiece.clockwork_diameter_mm
    then: gather
    else: too_small
  too_small:
    type: exception
    message: The {part} is too small for the {workpiece}.
  gather:
    type: parallel
    label: both parts to the gluing station
    branches:
      - part_to_station
      - workpiece_to_station
    next: hand_to_gluer
  part_to_station:
    type: call
    task: move_object
    args:
      object: part
      target: $location_G
    next: hand_to_gluer
  workpiece_to_station:
    type: call
    task: move_object
    args:
      object: workpiece
      target: $location_G
    next: hand_to_gluer
  hand_to_gluer:
    type: turnover
    next: glue
  glue:
    type: robot
    skill: glue
    location: $location_G
    inputs:
      object: part
      to: workpiece
    next: hand_back
    timeout: 180
  hand_back:
    type: turnover
    next: back
  back:
    type: call
    task: move_object
    args:
      object: workpiece
      target: home
    next: tell
  tell:
    type: interaction
    say: The {part} is glued to the {workpiece}.
    next: done
  done:
    type: end
