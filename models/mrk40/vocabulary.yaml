# yaml-language-server: $schema=../schema/vocabulary.schema.json
# Words of the MRK4.0 scenario per language: the tasks have no enum parameters, so only what the
# dialogue calls the parameters ("Welches Gehäuse?", "Ich verwende EdelGold B- als Gehäuse") and how it
# speaks about the tasks.
labels:
  housing: { de: Gehäuse }
  clockwork: { de: Uhrwerk }
  part: { de: Teil }
  workpiece: { de: Werkstück }
  object: { de: Objekt }
  finished watch: { de: fertige Uhr }
  target location: { de: Zielort }
# How the dialogue speaks about each task ("I'll bring EdelGold B- to your workplace").
tasks:
  bring_object:
    will: { en: "bring {object} to your workplace", de: "{object} zu Ihrem Arbeitsplatz bringen" }
    done: { en: "{object} is at your workplace", de: "{object} ist an Ihrem Arbeitsplatz" }
  bring_matching_screws:
    will: { en: "bring the screws for {housing} and {clockwork}", de: "die Schrauben für {housing} und {clockwork} bringen" }
    done: { en: "the screws for {housing} and {clockwork} are at your workplace", de: "die Schrauben für {housing} und {clockwork} sind an Ihrem Arbeitsplatz" }
  glue_objects:
    will: { en: "glue {part} to {workpiece}", de: "{part} auf {workpiece} kleben" }
    done: { en: "{part} is glued to {workpiece}", de: "{part} ist auf {workpiece} geklebt" }
  inspect_object:
    will: { en: "inspect {object}", de: "{object} prüfen" }
    done: { en: "{object} is inspected", de: "{object} ist geprüft" }
  ship_object:
    will: { en: "ship {x}", de: "{x} verschicken" }
    done: { en: "{x} is on its way", de: "{x} ist unterwegs" }
