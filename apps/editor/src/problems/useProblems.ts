import { useEffect, useMemo, useRef, useState } from 'react';
import { useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { theValidator, useModel } from '../store/modelStore.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { fleetProblems } from './fleetCheck.ts';
import { taskProblems, type Problem } from './problems.ts';

const DEBOUNCE_MS = 200;

/**
 * Core's validation of the working copy, run in the page a moment after the last edit, plus the
 * fleet check against the robots' skills × locations. `checking` is true while an edit waits.
 */
export function useProblems(): { problems: readonly Problem[]; checking: boolean } {
  const t = useT();
  const task = useEditor((s) => s.task);
  const generation = useModel((s) => s.generation);
  const robots = useScenario((s) => s.robots);
  const locations = useScenario((s) => s.locations);
  const names = useCatalogue();
  const [checked, setChecked] = useState<{ task: unknown; problems: readonly Problem[] }>({ task: null, problems: [] });
  // The first check runs at once; later ones wait for the edits to pause. A ref, as a finished check must not start another.
  const checkedOnce = useRef(false);
  useEffect(() => {
    if (!task || generation === 0) return;
    let live = true;
    const timer = setTimeout(
      () => {
        void theValidator()
          .validate(task)
          .then((issues) => {
            if (!live || !issues) return;
            checkedOnce.current = true;
            setChecked({
              task,
              problems: [...taskProblems(issues), ...fleetProblems(task, robots, locations, t, names.skillLabel)],
            });
          });
      },
      checkedOnce.current ? DEBOUNCE_MS : 0,
    );
    return () => {
      live = false;
      clearTimeout(timer);
    };
  }, [task, generation, robots, locations, t, names.skillLabel]);
  return useMemo(() => ({ problems: checked.problems, checking: checked.task !== task }), [checked, task]);
}
