// Entry point of the VDA 5050 message layer: import from here.
export * from './vda5050Types.ts';
export * from './topics.ts';
export * from './header.ts';
export * from './validate.ts';
export * from './skills.ts';
