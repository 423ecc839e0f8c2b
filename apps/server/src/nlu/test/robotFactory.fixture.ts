// A small but realistic bilingual (en/de) corpus for a robot watch factory, generated the way a
// corpus exporter does it: sentence templates × entity values/synonyms, with exact spans. The
// held-out lists are hand-written paraphrases that are NOT in the training templates (a test
// checks that), so they measure generalisation rather than memory.
import type { EntitySpan, EntityType, TrainingCorpus, TrainingExample } from '@skillflow/core';
import type { HeldOutExample } from '../evaluate.ts';

type Lang = 'en' | 'de';
type Slot = 'object' | 'object2' | 'colour' | 'direction' | 'location';

function entityTypes(lang: Lang): EntityType[] {
  const v = (value: string, en: string[], de: string[]) => ({ value, synonyms: lang === 'en' ? en : de });
  return [
    {
      name: 'object',
      values: [
        v('EdelGold B-', ['gold housing', 'golden housing'], ['Goldgehäuse', 'goldenes Gehäuse']),
        v('Precise Clock A3', ['clockwork', 'clock movement'], ['Uhrwerk']),
        v('Crystalclear 45mm', ['watch glass', 'crystal glass'], ['Uhrglas', 'Saphirglas']),
        v('brown leather band', ['leather strap', 'brown strap'], ['braunes Lederband', 'Lederarmband']),
        v('Kühlkörper K2', ['heat sink', 'cooler'], ['Kühlkörper', 'Kühlblech']),
        v('Nuts & Bolts Kit', ['screw set'], ['Schraubenset', 'Schrauben & Muttern']),
        v('Gearbox G7', ['gearbox'], ['Getriebe', 'Gearbox']),
      ],
    },
    {
      name: 'colour',
      values: [
        v('red', [], ['rot']),
        v('blue', [], ['blau']),
        v('green', [], ['grün']),
        v('yellow', [], ['gelb']),
        v('black', [], ['schwarz']),
        v('white', [], ['weiß']),
      ],
    },
    {
      name: 'direction',
      values: [
        v('left', [], ['links']),
        v('right', [], ['rechts']),
        v('top', [], ['oben']),
        v('bottom', [], ['unten']),
      ],
    },
    {
      // "gearbox" is also an object: the engine must pick the type from the intent.
      name: 'location',
      values: [
        v('warehouse', ['storage'], ['Lager', 'Hochregallager']),
        v('assembly line', [], ['Montagelinie', 'Fließband']),
        v('quality lab', ['lab'], ['Prüflabor', 'Labor']),
        v('shipping dock', ['dock'], ['Warenausgang', 'Versand']),
        v('gearbox cell', ['gearbox'], ['Gearbox']),
      ],
    },
  ];
}

const TEMPLATES: Record<Lang, Record<string, string[]>> = {
  en: {
    bring_object: [
      'bring me the {object}',
      'bring the {object}',
      'can you bring me the {object}',
      'please bring the {object} to the {location}',
      'I need the {object}',
      'fetch the {object}',
      'fetch me the {object} please',
      'get me the {object}',
      'hand me the {object}',
      'could you get the {object} for me',
      'bring {object} to the {location}',
      'I want the {object} here',
      'deliver the {object} to me',
      'bring over the {object}',
      'grab the {object} for me',
      "I'd like to have the {object}",
    ],
    ship_object: [
      'ship the {object} to the {location}',
      'send the {object} to the {location}',
      'ship the {object}',
      'please ship {object} to {location}',
      'dispatch the {object} to the {location}',
      'the {object} has to be shipped to the {location}',
      'send {object} off to the {location}',
      'can you ship the {object}',
      'ship out the {object}',
      'prepare the {object} for shipment',
      'send the {object} out',
      'package the {object} and ship it to the {location}',
      'get the {object} shipped',
      'the {object} must be sent to the customer',
    ],
    inspect_object: [
      'inspect the {object}',
      'check the {object}',
      'please inspect the {object}',
      'can you check the {object} for defects',
      'examine the {object}',
      'take a look at the {object}',
      'run a quality check on the {object}',
      'is the {object} ok',
      'look for scratches on the {object}',
      'verify the {object}',
      'test the {object}',
      'inspect the {object} in the {location}',
      'do an inspection of the {object}',
      'check whether the {object} is damaged',
    ],
    glue_objects: [
      'glue the {object} to the {object2}',
      'glue {object} and {object2} together',
      'stick the {object} onto the {object2}',
      'attach the {object} to the {object2} with glue',
      'bond the {object} to the {object2}',
      'please glue the {object} on the {object2}',
      'apply glue to the {object} and press it on the {object2}',
      'glue the {object} to the {direction} side of the {object2}',
      'can you glue the {object} onto the {object2}',
      'fix the {object} to the {object2} with adhesive',
      'join the {object} and the {object2} with glue',
      'put some glue on the {object}',
    ],
    paint_object: [
      'paint the {object} {colour}',
      'paint the {object} in {colour}',
      'spray the {object} {colour}',
      'colour the {object} {colour}',
      'please paint {object} {colour}',
      'give the {object} a {colour} coat',
      'I want the {object} painted {colour}',
      'can you paint the {object}',
      'paint the {direction} of the {object} {colour}',
      'coat the {object} with {colour} paint',
      'make the {object} {colour}',
      'repaint the {object} in {colour}',
    ],
    rotate_object: [
      'rotate the {object} to the {direction}',
      'turn the {object} {direction}',
      'rotate {object} {direction}',
      'turn the {object} to the {direction}',
      'please rotate the {object} by 90 degrees to the {direction}',
      'spin the {object} to the {direction}',
      'flip the {object} so the {direction} faces up',
      'can you turn the {object} around',
      'rotate the {object} clockwise',
      'twist the {object} to the {direction}',
      'turn the {object} so that the {direction} side is up',
      'rotate the {object} a quarter turn {direction}',
    ],
  },
  de: {
    bring_object: [
      'bring mir das {object}',
      'bring das {object}',
      'kannst du mir das {object} bringen',
      'bitte bring das {object} zur {location}',
      'ich brauche das {object}',
      'hol mir das {object}',
      'hol das {object} bitte',
      'gib mir das {object}',
      'könntest du das {object} holen',
      'bring das {object} zum {location}',
      'ich hätte gern das {object}',
      'reich mir das {object}',
      'bringe mir bitte das {object}',
      'besorg mir das {object}',
    ],
    ship_object: [
      'versende das {object} zum {location}',
      'versende das {object}',
      'schick das {object} zum {location}',
      'bitte versende {object} an {location}',
      'das {object} muss zum {location} verschickt werden',
      'liefere das {object} an das {location}',
      'verschick das {object}',
      'kannst du das {object} versenden',
      'mach das {object} versandfertig',
      'schicke das {object} raus',
      'das {object} soll ins {location} geliefert werden',
      'versende das {object} bitte heute noch',
    ],
    inspect_object: [
      'prüfe das {object}',
      'überprüfe das {object}',
      'kontrolliere das {object}',
      'bitte prüf das {object} auf Fehler',
      'untersuche das {object}',
      'schau dir das {object} an',
      'mach eine Qualitätskontrolle am {object}',
      'ist das {object} in Ordnung',
      'such nach Kratzern auf dem {object}',
      'teste das {object}',
      'kannst du das {object} inspizieren',
      'prüfe ob das {object} beschädigt ist',
    ],
    glue_objects: [
      'klebe das {object} an das {object2}',
      'kleb {object} und {object2} zusammen',
      'klebe das {object} auf das {object2}',
      'befestige das {object} mit Kleber am {object2}',
      'verklebe das {object} mit dem {object2}',
      'bitte kleb das {object} an das {object2}',
      'trag Kleber auf das {object} auf und drück es auf das {object2}',
      'klebe das {object} {direction} an das {object2}',
      'kannst du das {object} auf das {object2} kleben',
      'verbinde das {object} und das {object2} mit Klebstoff',
    ],
    paint_object: [
      'lackiere das {object} {colour}',
      'male das {object} {colour} an',
      'streiche das {object} {colour}',
      'bitte lackier {object} {colour}',
      'sprüh das {object} {colour}',
      'das {object} soll {colour} lackiert werden',
      'färbe das {object} {colour}',
      'kannst du das {object} lackieren',
      'lackiere das {object} {direction} {colour}',
      'gib dem {object} eine neue Farbe',
    ],
    rotate_object: [
      'dreh das {object} nach {direction}',
      'drehe das {object} {direction} herum',
      'rotiere das {object} nach {direction}',
      'bitte dreh {object} nach {direction}',
      'dreh das {object} um 90 Grad nach {direction}',
      'wende das {object} nach {direction}',
      'kannst du das {object} umdrehen',
      'rotiere das {object} im Uhrzeigersinn',
      'dreh das {object} so dass es nach {direction} zeigt',
      'kipp das {object} nach {direction}',
    ],
  },
};

const VARIANTS_PER_TEMPLATE = 4;

function surfaces(type: EntityType): Array<{ text: string; value: string }> {
  return type.values.flatMap((v) => [v.value, ...v.synonyms].map((text) => ({ text, value: v.value })));
}

function buildCorpus(lang: Lang): TrainingCorpus {
  const entities = entityTypes(lang);
  const pools = new Map(entities.map((t) => [t.name, surfaces(t)]));
  const intents = Object.entries(TEMPLATES[lang]).map(([name, templates]) => {
    const examples: TrainingExample[] = [];
    templates.forEach((template, ti) => {
      for (let v = 0; v < VARIANTS_PER_TEMPLATE; v++) {
        let text = '';
        const spans: EntitySpan[] = [];
        let rest = template;
        for (let m = /\{(\w+)\}/.exec(rest); m !== null; m = /\{(\w+)\}/.exec(rest)) {
          text += rest.slice(0, m.index);
          const slot = m[1] as Slot;
          const entity = slot === 'object2' ? 'object' : slot;
          const pool = pools.get(entity)!;
          // Different offsets per slot so that object and object2 differ.
          const pick = pool[(ti * VARIANTS_PER_TEMPLATE + v + (slot === 'object2' ? 3 : 0)) % pool.length]!;
          spans.push({ entity, value: pick.value, start: text.length, end: text.length + pick.text.length });
          text += pick.text;
          rest = rest.slice(m.index + m[0].length);
        }
        text += rest;
        examples.push({ text, entities: spans });
      }
    });
    return { name, examples };
  });
  return { lang, intents, entities };
}

export const robotFactoryCorpora: readonly TrainingCorpus[] = [buildCorpus('en'), buildCorpus('de')];

/** `[surface, entity, value]`; surfaces are located left to right in `text`. */
export type EntityNote = readonly [surface: string, entity: string, value: string];

/** Builds a held-out example, computing exact spans from the surfaces. */
export function heldOut(lang: string, intent: string | null, text: string, ...notes: EntityNote[]): HeldOutExample {
  let from = 0;
  const entities = notes.map(([surface, entity, value]) => {
    const start = text.indexOf(surface, from);
    if (start < 0) throw new Error(`"${surface}" not in "${text}"`);
    from = start + surface.length;
    return { entity, value, start, end: from };
  });
  return { text, lang, intent, entities };
}

const GOLD = 'EdelGold B-';
const CLOCK = 'Precise Clock A3';
const GLASS = 'Crystalclear 45mm';
const BAND = 'brown leather band';
const SINK = 'Kühlkörper K2';
const KIT = 'Nuts & Bolts Kit';
const GEAR = 'Gearbox G7';
const o = (surface: string, value: string): EntityNote => [surface, 'object', value];
const c = (surface: string, value: string): EntityNote => [surface, 'colour', value];
const d = (surface: string, value: string): EntityNote => [surface, 'direction', value];
const l = (surface: string, value: string): EntityNote => [surface, 'location', value];

export const robotFactoryHeldOutEn: readonly HeldOutExample[] = [
  heldOut('en', 'bring_object', 'would you mind bringing me the gold housing', o('gold housing', GOLD)),
  heldOut('en', 'bring_object', 'bring the clockwork over here', o('clockwork', CLOCK)),
  heldOut('en', 'bring_object', 'go get the watch glass', o('watch glass', GLASS)),
  heldOut('en', 'bring_object', "I'd like the heat sink please", o('heat sink', SINK)),
  heldOut('en', 'bring_object', 'pass me the leather strap', o('leather strap', BAND)),
  heldOut('en', 'bring_object', 'can I have the screw set', o('screw set', KIT)),
  heldOut('en', 'bring_object', 'please fetch the Crystalclear 45mm for me', o('Crystalclear 45mm', GLASS)),
  heldOut('en', 'bring_object', 'Bring the EdelGold B- over to me, please', o('EdelGold B-', GOLD)),
  heldOut(
    'en',
    'ship_object',
    'ship that gearbox over to the warehouse',
    o('gearbox', GEAR),
    l('warehouse', 'warehouse'),
  ),
  heldOut(
    'en',
    'ship_object',
    'send the clockwork over to the shipping dock',
    o('clockwork', CLOCK),
    l('shipping dock', 'shipping dock'),
  ),
  heldOut('en', 'ship_object', 'please dispatch the brown leather band', o('brown leather band', BAND)),
  heldOut(
    'en',
    'ship_object',
    'the heat sink needs to be shipped to the quality lab',
    o('heat sink', SINK),
    l('quality lab', 'quality lab'),
  ),
  heldOut(
    'en',
    'ship_object',
    'could you send the gold housing off to storage',
    o('gold housing', GOLD),
    l('storage', 'warehouse'),
  ),
  heldOut(
    'en',
    'ship_object',
    'ship the screw set to the assembly line today',
    o('screw set', KIT),
    l('assembly line', 'assembly line'),
  ),
  heldOut(
    'en',
    'ship_object',
    'Precise Clock A3 should be shipped to the dock',
    o('Precise Clock A3', CLOCK),
    l('dock', 'shipping dock'),
  ),
  heldOut('en', 'inspect_object', 'have a look at the gold housing', o('gold housing', GOLD)),
  heldOut('en', 'inspect_object', 'check the watch glass for cracks', o('watch glass', GLASS)),
  heldOut('en', 'inspect_object', 'examine the leather strap closely', o('leather strap', BAND)),
  heldOut('en', 'inspect_object', 'is the heat sink damaged', o('heat sink', SINK)),
  heldOut('en', 'inspect_object', 'please run an inspection on the gearbox', o('gearbox', GEAR)),
  heldOut('en', 'inspect_object', 'inspect Kühlkörper K2 for defects please', o('Kühlkörper K2', SINK)),
  heldOut('en', 'inspect_object', 'could you test the clock movement', o('clock movement', CLOCK)),
  heldOut(
    'en',
    'glue_objects',
    'glue the watch glass onto the clockwork',
    o('watch glass', GLASS),
    o('clockwork', CLOCK),
  ),
  heldOut(
    'en',
    'glue_objects',
    'stick the leather strap to the gold housing',
    o('leather strap', BAND),
    o('gold housing', GOLD),
  ),
  heldOut(
    'en',
    'glue_objects',
    'attach the heat sink to the gearbox using glue',
    o('heat sink', SINK),
    o('gearbox', GEAR),
  ),
  heldOut(
    'en',
    'glue_objects',
    'bond the Crystalclear 45mm and the EdelGold B- together',
    o('Crystalclear 45mm', GLASS),
    o('EdelGold B-', GOLD),
  ),
  heldOut('en', 'glue_objects', 'glue the screw set firmly onto the cooler', o('screw set', KIT), o('cooler', SINK)),
  heldOut(
    'en',
    'glue_objects',
    'use glue to join the clockwork and the watch glass',
    o('clockwork', CLOCK),
    o('watch glass', GLASS),
  ),
  heldOut('en', 'paint_object', 'paint the whole gold housing blue', o('gold housing', GOLD), c('blue', 'blue')),
  heldOut('en', 'paint_object', 'spray the heat sink black please', o('heat sink', SINK), c('black', 'black')),
  heldOut('en', 'paint_object', 'I need the leather strap painted red', o('leather strap', BAND), c('red', 'red')),
  heldOut('en', 'paint_object', 'could you paint the gearbox green', o('gearbox', GEAR), c('green', 'green')),
  heldOut('en', 'paint_object', 'give the clockwork a white paint job', o('clockwork', CLOCK), c('white', 'white')),
  heldOut('en', 'paint_object', 'coat the screw set in yellow', o('screw set', KIT), c('yellow', 'yellow')),
  heldOut('en', 'rotate_object', 'turn the gold housing towards the left', o('gold housing', GOLD), d('left', 'left')),
  heldOut('en', 'rotate_object', 'rotate the clockwork right', o('clockwork', CLOCK), d('right', 'right')),
  heldOut(
    'en',
    'rotate_object',
    'spin the heat sink so the bottom faces up',
    o('heat sink', SINK),
    d('bottom', 'bottom'),
  ),
  heldOut('en', 'rotate_object', 'please turn the gearbox to the right side', o('gearbox', GEAR), d('right', 'right')),
  heldOut('en', 'rotate_object', 'rotate the watch glass towards the top', o('watch glass', GLASS), d('top', 'top')),
  heldOut('en', 'rotate_object', 'twist the leather strap left a bit', o('leather strap', BAND), d('left', 'left')),
];

export const robotFactoryHeldOutDe: readonly HeldOutExample[] = [
  heldOut('de', 'bring_object', 'Bring mir doch mal das Uhrwerk', o('Uhrwerk', CLOCK)),
  heldOut('de', 'bring_object', 'bringen Sie mir bitte das Goldgehäuse', o('Goldgehäuse', GOLD)),
  heldOut('de', 'bring_object', 'hol bitte schnell das Uhrglas', o('Uhrglas', GLASS)),
  heldOut('de', 'bring_object', 'ich bräuchte den Kühlkörper', o('Kühlkörper', SINK)),
  heldOut('de', 'bring_object', 'gib mir mal das Lederarmband', o('Lederarmband', BAND)),
  heldOut('de', 'bring_object', 'kannst du mir das Schraubenset holen', o('Schraubenset', KIT)),
  heldOut('de', 'ship_object', 'schick das Getriebe ins Lager', o('Getriebe', GEAR), l('Lager', 'warehouse')),
  heldOut(
    'de',
    'ship_object',
    'versende das Uhrwerk über den Warenausgang',
    o('Uhrwerk', CLOCK),
    l('Warenausgang', 'shipping dock'),
  ),
  heldOut('de', 'ship_object', 'bitte das braune Lederband verschicken', o('braune Lederband', BAND)),
  heldOut(
    'de',
    'ship_object',
    'das Goldgehäuse muss heute ins Prüflabor geschickt werden',
    o('Goldgehäuse', GOLD),
    l('Prüflabor', 'quality lab'),
  ),
  heldOut(
    'de',
    'ship_object',
    'verschicke den Kühlkörper an die Montagelinie',
    o('Kühlkörper', SINK),
    l('Montagelinie', 'assembly line'),
  ),
  heldOut('de', 'inspect_object', 'überprüf mal das Uhrglas', o('Uhrglas', GLASS)),
  heldOut('de', 'inspect_object', 'kontrollier bitte das Getriebe', o('Getriebe', GEAR)),
  heldOut('de', 'inspect_object', 'ist der Kühlkörper beschädigt', o('Kühlkörper', SINK)),
  heldOut('de', 'inspect_object', 'schau mal nach ob das Lederarmband Kratzer hat', o('Lederarmband', BAND)),
  heldOut('de', 'inspect_object', 'untersuche das Goldgehäuse gründlich', o('Goldgehäuse', GOLD)),
  heldOut('de', 'glue_objects', 'kleb das Uhrglas auf das Uhrwerk', o('Uhrglas', GLASS), o('Uhrwerk', CLOCK)),
  heldOut(
    'de',
    'glue_objects',
    'befestige das Lederarmband mit Klebstoff am Goldgehäuse',
    o('Lederarmband', BAND),
    o('Goldgehäuse', GOLD),
  ),
  heldOut(
    'de',
    'glue_objects',
    'verklebe den Kühlkörper fest mit dem Getriebe',
    o('Kühlkörper', SINK),
    o('Getriebe', GEAR),
  ),
  heldOut(
    'de',
    'glue_objects',
    'kleb das Schraubenset an den Kühlkörper',
    o('Schraubenset', KIT),
    o('Kühlkörper', SINK),
  ),
  heldOut('de', 'paint_object', 'lackier das Goldgehäuse blau', o('Goldgehäuse', GOLD), c('blau', 'blue')),
  heldOut('de', 'paint_object', 'streich das Getriebe grün an', o('Getriebe', GEAR), c('grün', 'green')),
  heldOut('de', 'paint_object', 'das Uhrwerk bitte rot lackieren', o('Uhrwerk', CLOCK), c('rot', 'red')),
  heldOut('de', 'paint_object', 'den Kühlkörper schwarz besprühen', o('Kühlkörper', SINK), c('schwarz', 'black')),
  heldOut('de', 'paint_object', 'färb das Lederarmband gelb', o('Lederarmband', BAND), c('gelb', 'yellow')),
  heldOut('de', 'rotate_object', 'dreh bitte das Uhrwerk nach links', o('Uhrwerk', CLOCK), d('links', 'left')),
  heldOut('de', 'rotate_object', 'rotier das Getriebe nach rechts', o('Getriebe', GEAR), d('rechts', 'right')),
  heldOut(
    'de',
    'rotate_object',
    'kannst du das Goldgehäuse nach oben drehen',
    o('Goldgehäuse', GOLD),
    d('oben', 'top'),
  ),
  heldOut(
    'de',
    'rotate_object',
    'drehe den Kühlkörper langsam nach unten',
    o('Kühlkörper', SINK),
    d('unten', 'bottom'),
  ),
  heldOut('de', 'rotate_object', 'das Uhrglas nach rechts drehen', o('Uhrglas', GLASS), d('rechts', 'right')),
];

export const robotFactoryHeldOut: readonly HeldOutExample[] = [...robotFactoryHeldOutEn, ...robotFactoryHeldOutDe];

/** Out-of-domain input and gibberish: the engine should not be confident about any intent. */
export const robotFactoryOutOfScope: readonly HeldOutExample[] = [
  heldOut('en', null, 'asdf qwer zxcv'),
  heldOut('en', null, 'blorp fizzle wug'),
  heldOut('en', null, 'lorem ipsum dolor sit amet'),
  heldOut('en', null, 'the weather is lovely in spring'),
  heldOut('en', null, 'purple monkey dishwasher'),
  heldOut('en', null, 'qwertyuiop'),
  heldOut('en', null, 'who is going to win the election'),
  heldOut('en', null, 'how do you make pancakes'),
  heldOut('de', null, 'blabla fasel schnurz'),
  heldOut('de', null, 'heute scheint die Sonne so schön'),
  heldOut('de', null, 'xyz ölk qwe'),
  heldOut('de', null, 'Kartoffelsalat mit Würstchen'),
  heldOut('de', null, 'wann fährt der nächste Zug nach Hamburg'),
  heldOut('de', null, 'mein Hund heißt Bello'),
];
