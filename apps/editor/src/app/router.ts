import { useSyncExternalStore } from 'react';

/**
 * The app's places, one URL each, so a link or a reload lands where the planner was. The server
 * answers every non-API path with the app (SPA fallback). Later views (runs, knowledge base,
 * voice) are further entries here and in the navigation.
 */
export type Route =
  | { readonly name: 'editor'; readonly task?: string }
  | { readonly name: 'scenario' }
  | { readonly name: 'runs' }
  /** One run: live while it runs, a replay with a timeline once it has ended. */
  | { readonly name: 'run'; readonly id: string }
  | { readonly name: 'kb'; readonly tab?: string }
  | { readonly name: 'export' }
  | { readonly name: 'voice' }
  | { readonly name: 'floor' };

export function parseRoute(pathname: string): Route {
  const parts = pathname.split('/').filter(Boolean).map(decodeURIComponent);
  switch (parts[0]) {
    case 'tasks':
      return parts[1] ? { name: 'editor', task: parts[1] } : { name: 'editor' };
    case 'scenario':
      return { name: 'scenario' };
    case 'runs':
      return parts[1] ? { name: 'run', id: parts[1] } : { name: 'runs' };
    case 'kb':
      return parts[1] ? { name: 'kb', tab: parts[1] } : { name: 'kb' };
    case 'export':
      return { name: 'export' };
    case 'voice':
      return { name: 'voice' };
    case 'floor':
      return { name: 'floor' };
    default:
      return { name: 'editor' };
  }
}

export function routePath(route: Route): string {
  switch (route.name) {
    case 'editor':
      return route.task ? `/tasks/${encodeURIComponent(route.task)}` : '/tasks';
    case 'run':
      return `/runs/${encodeURIComponent(route.id)}`;
    case 'kb':
      return route.tab ? `/kb/${encodeURIComponent(route.tab)}` : '/kb';
    default:
      return `/${route.name}`;
  }
}

const listeners = new Set<() => void>();
let guard: ((to: Route) => boolean) | undefined;

/** Asked before every in-app navigation (e.g. to keep unsaved changes); return false to stay. */
export function setNavigationGuard(fn: ((to: Route) => boolean) | undefined): void {
  guard = fn;
}

export function navigate(route: Route, options: { replace?: boolean } = {}): boolean {
  if (guard && !guard(route)) return false;
  const path = routePath(route);
  if (path !== location.pathname) {
    if (options.replace) history.replaceState(null, '', path);
    else history.pushState(null, '', path);
  }
  listeners.forEach((l) => {
    l();
  });
  return true;
}

function subscribe(l: () => void): () => void {
  listeners.add(l);
  window.addEventListener('popstate', l);
  return () => {
    listeners.delete(l);
    window.removeEventListener('popstate', l);
  };
}

export function useRoute(): Route {
  const path = useSyncExternalStore(subscribe, () => location.pathname);
  return parseRoute(path);
}
