/**
 * One colour per robot, the same in every view (plan overlay, Gantt chart, run, KB): robots take
 * colours in the fleet's order, so MobiPick is the same blue in the plan and in the replay.
 * Qualitative palette (Tableau 10, slightly darkened for white text and for 3:1 contrast on white).
 */
const PALETTE = [
  '#3b6fb6',
  '#e07b28',
  '#3f9a4a',
  '#c23b3b',
  '#8460b5',
  '#8c5a4b',
  '#cf5fa8',
  '#6e6e6e',
  '#9a9a24',
  '#1f9db0',
] as const;

export function robotColour(robot: string, fleet: readonly string[]): string {
  const i = fleet.indexOf(robot);
  if (i >= 0) return PALETTE[i % PALETTE.length]!;
  // A robot the fleet list does not know (yet): a stable colour from its name.
  let h = 0;
  for (const ch of robot) h = (h * 31 + ch.charCodeAt(0)) >>> 0;
  return PALETTE[h % PALETTE.length]!;
}
