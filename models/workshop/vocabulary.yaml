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
  top: { en: [top, on top, above, upper side], de: [oben, nach oben, obere Seite, darüber] }
  bottom: { en: [bottom, below, underneath, lower side], de: [unten, nach unten, untere Seite, darunter] }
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
