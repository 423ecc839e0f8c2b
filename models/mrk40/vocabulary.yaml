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
    say:
      tell_here: { de: "{object} ist schon an Ihrem Arbeitsplatz." }
      out_of_stock: { de: "{object} ist nicht im Lager, es ist bei {A}." }
      announce: { de: "Ich bringe Ihnen {object}." }
      arrived: { de: "{object} ist an Ihrem Arbeitsplatz." }
  bring_matching_screws:
    will: { en: "bring the screws for {housing} and {clockwork}", de: "die Schrauben für {housing} und {clockwork} bringen" }
    done: { en: "the screws for {housing} and {clockwork} are at your workplace", de: "die Schrauben für {housing} und {clockwork} sind an Ihrem Arbeitsplatz" }
    say:
      no_thread: { de: "Ich habe keine Schrauben mit dem Gewinde von {housing}." }
      too_short: { de: "Die Schrauben mit dem passenden Gewinde sind zu kurz, es werden {needed} mm gebraucht." }
      tell: { de: "Hier sind {screw} Schrauben für {housing}." }
  glue_objects:
    will: { en: "glue {part} to {workpiece}", de: "{part} auf {workpiece} kleben" }
    done: { en: "{part} is glued to {workpiece}", de: "{part} ist auf {workpiece} geklebt" }
    say:
      too_small: { de: "{part} ist zu klein für {workpiece}." }
      tell: { de: "{part} ist auf {workpiece} geklebt." }
  inspect_object:
    will: { en: "inspect {object}", de: "{object} prüfen" }
    done: { en: "{object} is inspected", de: "{object} ist geprüft" }
    say:
      not_inspectable: { de: "{object} kann nicht geprüft werden." }
      defect_found: { de: "Die Prüfung hat einen Mangel an {object} gefunden." }
  ship_object:
    will: { en: "ship {x}", de: "{x} verschicken" }
    done: { en: "{x} is on its way", de: "{x} ist unterwegs" }
    say:
      inspection_failed: { de: "Die Prüfung von {x} ist fehlgeschlagen, deshalb wurde es nicht verschickt. Bitte sehen Sie es sich an." }
      shipped: { de: "{x} ist an der Versandstation." }
  move_object:
    say:
      blocked_route: { de: "Der Weg zu {target} ist versperrt, bitte prüfen Sie die Strecke." }
