/**
 * A ref callback that focuses its element when it appears: the field a search box, picker, login
 * form or in-place edit opens on, so the user types straight away. A module-level function, so
 * React calls it once per element, not on every render.
 */
export function focusOnMount(element: HTMLElement | null): void {
  element?.focus();
}
