/** A property value as written in the model YAML. `null` means "declared, no value yet". */
export type PropertyValue =
  | null
  | boolean
  | number
  | string
  | readonly PropertyValue[]
  | { readonly [key: string]: PropertyValue };
