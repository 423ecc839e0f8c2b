# yaml-language-server: $schema=../schema/vocabulary.schema.json
# Words of the virtual workshop per language (issue 11/12): what workers say for the enum values of
# the tasks (the first word is the one the dialogue speaks) and what the parameter labels are called.
# The task always receives the canonical value on the left.
values:
  # paint_part: colour
  red: { en: [red], de: [rot, rote, roten, roter, rotes] }
  blue: { en: [blue], de: [blau, blaue, blauen, blauer, blaues] }
  green: { en: [green], de: [grün, grüne, grünen, grüner, grünes] }
  yellow: { en: [yellow], de: [gelb, gelbe, gelben, gelber, gelbes] }
  black: { en: [black], de: [schwarz, schwarze, schwarzen, schwarzer, schwarzes] }
  white: { en: [white], de: [weiß, weiße, weißen, weißer, weißes] }
  # attach_part: direction (Snake: beside the part added last)
  left: { en: [left, left side, to the left], de: [links, linke Seite, nach links] }
  right: { en: [right, right side, to the right], de: [rechts, rechte Seite, nach rechts] }
  top: { en: [top, on top, above, upper side], de: [oben, nach oben, obere Seite, darüber, über, oberhalb] }
  bottom: { en: [bottom, below, underneath, beneath, under, lower side], de: [unten, nach unten, untere Seite, darunter, unter, unterhalb] }
  # attach_part: method
  glue: { en: [glue, glued, gluing, adhesive], de: [Kleber, Klebstoff, kleben, geklebt, Leim] }
  screw: { en: [screw, screws, screwed, screwing], de: [Schrauben, Schraube, schrauben, geschraubt, verschrauben] }
labels:
  part: { de: Teil }
  colour: { de: Farbe }
  direction: { de: Richtung }
  method: { de: Befestigung }
  workpiece: { de: Werkstück }
  object: { de: Objekt }
  target location: { de: Zielort }
# How the dialogue speaks about each task ("I'll paint Ball 1 red", "Done: Ball 1 is red now"): of
# several phrases the first whose placeholders all have values is spoken. `say` holds the tasks' own
# texts (interaction and exception nodes, by node id) in German; the task files write them in English.
tasks:
  bring_part:
    will: { en: "bring {part} to the workbench", de: "{part} zur Werkbank bringen" }
    done: { en: "{part} is on the workbench", de: "{part} liegt auf der Werkbank" }
    say:
      tell_here: { de: "{part} liegt schon auf der Werkbank." }
      arrived: { de: "{part} liegt auf der Werkbank." }
  paint_part:
    # The second phrase reads the task back while the colour is still open ("Soll ich Kugel 3 lackieren?").
    will: { en: ["paint {part} {colour}", "paint {part}"], de: ["{part} {colour} lackieren", "{part} lackieren"] }
    done: { en: "{part} is {colour} now", de: "{part} ist jetzt {colour}" }
    say:
      tell_already: { de: "{part} ist schon {colour}." }
      tell: { de: "{part} ist jetzt {colour} und liegt auf der Werkbank." }
  attach_part:
    will:
      # The last phrases read it back while the method is still open.
      en: ["{method} {part} to the {direction} of the last part", "{method} {part} to the workpiece", "attach {part} to the {direction} of the last part", "attach {part} to the workpiece"]
      de: ["{part} {direction} mit {method} befestigen", "{part} mit {method} am Werkstück befestigen", "{part} {direction} befestigen", "{part} am Werkstück befestigen"]
    done:
      en: ["{part} is attached to the {direction}", "{part} is attached"]
      de: ["{part} ist {direction} befestigt", "{part} ist befestigt"]
    say:
      no_workpiece: { de: "Auf der Werkbank liegt kein Werkstück, an dem ich {part} befestigen kann." }
      taken_part: { de: "{part} ist schon an {part.attached_to} befestigt." }
      occupied: { de: "Auf der Seite {direction} von {wp.last_part} ist schon ein Teil (Feld {nx}, {ny})." }
      tell: { de: "{part} ist jetzt ein Teil von {wp}." }
  move_part:
    say:
      blocked_route: { de: "Der Weg zu {target} ist versperrt, bitte prüfen Sie die Strecke." }
  ship_workpiece:
    will: { en: "ship {workpiece} to the customer", de: "{workpiece} an den Kunden verschicken" }
    done: { en: "{workpiece} is on its way to the customer", de: "{workpiece} ist unterwegs zum Kunden" }
    say:
      nothing: { de: "{workpiece} hat noch keine Teile, es gibt nichts zu verschicken." }
      shipped: { de: "{workpiece} ist unterwegs zum Kunden." }
      no_blank: { de: "Im Lager ist kein leeres Werkstück mehr." }
      new_one: { de: "{blank} liegt für die nächste Konstruktion auf der Werkbank." }
