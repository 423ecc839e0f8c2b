# yaml-language-server: $schema=../schema/vocabulary.schema.json
# Words of the MRK4.0 scenario per language: the tasks have no enum parameters, so only what the
# dialogue calls the parameters ("Welches Gehäuse?", "Ich verwende EdelGold B- als Gehäuse").
labels:
  housing: { de: Gehäuse }
  clockwork: { de: Uhrwerk }
  part: { de: Teil }
  workpiece: { de: Werkstück }
  object: { de: Objekt }
  finished watch: { de: fertige Uhr }
  target location: { de: Zielort }
