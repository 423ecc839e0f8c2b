// What a listener keeps of an utterance: the slips of self-repairs, a question tag and a degree
// adverb that names nothing ("right away") blanked out (offsets kept), for the engine's
// classification and the dialogue's arguments alike.
import { withoutDegreeAdverbs } from './degreeAdverbs.ts';
import { withoutQuestionTag } from './questionTags.ts';
import { selfRepairs, withoutReparanda, type SelfRepair } from './selfRepair.ts';

export function heardText(
  text: string,
  lang: string,
  repairs: readonly SelfRepair[] = selfRepairs(text, lang),
): string {
  return withoutDegreeAdverbs(withoutQuestionTag(withoutReparanda(text, lang, repairs), lang), lang);
}
