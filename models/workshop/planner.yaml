# yaml-language-server: $schema=../schema/planner.schema.json
# Planner settings for the workshop scenario (thesis §8.1); see packages/core/src/plan/config.ts.
weights:
  skillCount: 1
  uniqueness: 2
  usage: 1
  location: 0.1
actionOverheadS: 2
usage:
  move: 10
  grab: 10
  store: 8
  paint: 4
  glue: 3
  screw: 3
runnersUp: 5
