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
        - glue {part} onto the {workpiece}
        - stick the {part} onto the {workpiece}
        - could you glue the {part} to the {workpiece}
        - please attach the {part} to the {workpiece}
        - fix the {part} to the {workpiece} with glue
        - bond the {part} to the {workpiece}
        - the {part} has to be glued onto the {workpiece}
        - I want the {part} glued to the {workpiece}
        - glue the {part} and the {workpiece} together
        - put the {part} on the {workpiece} and glue it
        - can you stick {part} on {workpiece}
        - have the {part} glued onto the {workpiece}
        - mount the {part} on the {workpiece} with adhesive
        - use glue to attach the {part} to the {workpiece}
        - the {workpiece} needs the {part} glued on
        - please apply the {part} to the {workpiece} with glue
        - let's glue the {part} on the {workpiece}
      de:
        - klebe {part} an {workpiece}
        - bitte klebe {part} auf {workpiece}
        - kleb {part} an {workpiece}
        - kleb {part} auf {workpiece}
        - klebe bitte {part} auf {workpiece}
        - kleben Sie {part} auf {workpiece}
        - kannst du {part} auf {workpiece} kleben
        - könnten Sie {part} an {workpiece} kleben
        - "{part} soll auf {workpiece} geklebt werden"
        - "{part} muss an {workpiece} geklebt werden"
        - ich möchte {part} auf {workpiece} kleben
        - bitte {part} auf {workpiece} kleben
        - verklebe {part} mit {workpiece}
        - verkleb bitte {part} mit {workpiece}
        - "{part} und {workpiece} zusammenkleben"
        - kleb {part} und {workpiece} zusammen
        - befestige {part} mit Kleber an {workpiece}
        - klebe den {part} auf das {workpiece}
        - "{part} auf {workpiece} aufkleben"
        - kleb mir {part} an {workpiece} dran
        - kannst du {workpiece} mit {part} verkleben
        - würdest du {part} auf {workpiece} kleben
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
      part is not ClockworkGlassInterface or workpiece is not HousingClockworkInterface or part.glass_diameter_mm ==
      null or workpiece.clockwork_diameter_mm == null or part.glass_diameter_mm >= workpiece.clockwork_diameter_mm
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
