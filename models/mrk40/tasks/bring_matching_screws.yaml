# yaml-language-server: $schema=../../schema/task.schema.json
id: bring_matching_screws
description: >-
  Bring screws that fit the workpiece at hand (thesis §7.3.1, Fig. 76, and §7.5 step 3): the thread must match the
  housing's screw holes (ScrewParameter), and the screw must be at least as long as the hole depth plus the clockwork's
  flange.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      housing:
        type: object
        concepts:
          - Housing
      clockwork:
        type: object
        concepts:
          - Clockwork
    sentences:
      en:
        - hand me the appropriate screws
        - bring me the matching screws for {housing}
        - I need screws for the {housing} and the {clockwork}
        - which screws fit the {housing}? bring them
      de:
        - gib mir die passenden Schrauben
        - bring mir passende Schrauben für {housing}
        - ich brauche Schrauben für {housing} und {clockwork}
    next: find_screw
  find_screw:
    type: computation
    steps:
      - set: needed
        value: housing.hole_depth_mm + clockwork.flange_thickness_mm
      - find: screw
        concepts:
          - Screw
        where:
          thread_diameter_mm: housing.thread_diameter_mm
        nearest_to: location("Workplace")
    next: long_enough
    not_found: no_thread
  no_thread:
    type: exception
    message: I have no screws with the thread of the {housing}.
  long_enough:
    type: if
    condition: screw.length_mm >= needed
    then: bring
    else: too_short
  too_short:
    type: exception
    message: The screws with the right thread are too short, {needed} mm are needed.
  bring:
    type: call
    task: move_object
    args:
      object: screw
      target: location("Workplace")
    next: tell
  tell:
    type: interaction
    say: Here are {screw} screws for the {housing}.
    next: done
  done:
    type: end
