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
        - I need matching screws
        - bring me screws that fit the {housing}
        - get me the right screws for the {housing}
        - which screws do I need for the {housing}
        - fetch the screws for the {housing} and the {clockwork}
        - I need screws to mount the {clockwork} in the {housing}
        - bring screws for {housing} with {clockwork}
        - give me fitting screws for the {housing}
        - can you bring me suitable screws
        - I need the right screws
        - please bring the screws for this housing
        - hand me screws for the {housing}
        - get me screws that fit {housing} and {clockwork}
        - which screws fit the {housing}? bring them
        - I'm out of screws for the {housing}
        - screws for the {housing} please
        - could you bring the correct screws for the {clockwork} and {housing}
        - bring the matching screws
        - I need screws to fasten the {clockwork} into the {housing}
        - what screws fit the {housing} and the {clockwork}? bring me some
      de:
        - gib mir die passenden Schrauben
        - bring mir passende Schrauben für {housing}
        - ich brauche Schrauben für {housing} und {clockwork}
        - ich brauche passende Schrauben
        - bring mir die passenden Schrauben
        - hol mir Schrauben für {housing}
        - welche Schrauben passen zu {housing}
        - welche Schrauben brauche ich für {housing} und {clockwork}
        - bring mir Schrauben, die zu {housing} passen
        - ich bräuchte die richtigen Schrauben für {housing}
        - gib mir Schrauben für {housing} und {clockwork}
        - kannst du mir passende Schrauben für {housing} bringen
        - bringen Sie mir bitte die passenden Schrauben
        - hol die richtigen Schrauben für {clockwork} und {housing}
        - ich brauche Schrauben, um {clockwork} in {housing} zu befestigen
        - mir fehlen Schrauben für {housing}
        - Schrauben für {housing} bitte
        - besorg mir passende Schrauben für {housing}
        - könnten Sie mir die Schrauben für {housing} holen
        - welche Schrauben passen, bring sie mir
        - die passenden Schrauben für {housing} und {clockwork} bitte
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
