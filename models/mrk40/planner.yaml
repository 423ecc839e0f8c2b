# yaml-language-server: $schema=../schema/planner.schema.json
# Planner settings for the MRK4.0 scenario (thesis §6.3.2). See packages/core/src/plan/config.ts
# for what each weight means and why its default is what it is.
weights:
  skillCount: 1
  uniqueness: 2
  usage: 1
  location: 0.1
actionOverheadS: 2
# Seeded usage frequencies per capability (relative): transports are what this workplace does most.
usage:
  move: 10
  grab: 10
  store: 8
  inspect: 3
  glue: 2
runnersUp: 5
