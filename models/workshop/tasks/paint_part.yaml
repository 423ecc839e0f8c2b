# yaml-language-server: $schema=../../schema/task.schema.json
id: paint_part
description: >-
  Paint a part (thesis §8.1: the warehouse only has black parts). The part travels to the paint shop, the paint robot
  paints it, and it is brought to the workbench, where the workpiece is built.
nodes:
  start:
    type: entry
    callable: true
    parameters:
      part:
        type: object
        concepts:
          - Part
      colour:
        type: enum
        values:
          - red
          - blue
          - green
          - yellow
          - black
          - white
    sentences:
      en:
        - paint the {part} {colour}
        - paint the {part} in {colour}
        - please paint {part} {colour}
        - I want the {part} painted {colour}
        - make the {part} {colour}
        - colour the {part} {colour}
        - can you paint the {part} {colour}
        - spray the {part} {colour}
        - give the {part} a {colour} coat
        - I need a {colour} {part}
        - repaint the {part} in {colour}
      de:
        - lackiere {part} {colour}
        - bitte lackiere {part} in {colour}
        - mal {part} {colour} an
        - streiche {part} {colour}
        - färbe {part} {colour}
        - kannst du {part} {colour} lackieren
        - ich möchte {part} in {colour} haben
        - "{part} soll {colour} werden"
        - lackier bitte {part} {colour}
        - ich brauche {part} in {colour}
    next: already
  already:
    type: if
    condition: part.colour == colour
    then: tell_already
    else: to_shop
  tell_already:
    type: interaction
    say: The {part} is already {colour}.
    next: done
  to_shop:
    type: call
    task: move_part
    args:
      object: part
      target: location("PaintShop")
    next: to_painter
  to_painter:
    type: turnover
    label: the paint robot takes over
    next: paint
  paint:
    type: robot
    skill: paint
    location: PaintShop
    inputs:
      object: part
      colour: colour
    next: from_painter
  from_painter:
    type: turnover
    label: the transporter takes over again
    next: back
  back:
    type: call
    task: move_part
    args:
      object: part
      target: location("Workbench")
    next: tell
  tell:
    type: interaction
    say: The {part} is {colour} now and on the workbench.
    next: done
  done:
    type: end
