// The only bridge from the store to React: useSyncExternalStore, notified at most once a frame,
// and a component re-renders only when the slice it selects changed (compared one level deep),
// so a 50 Hz stream redraws the battery, not every panel.
import { createContext, useCallback, useContext, useRef, useSyncExternalStore } from 'react';
import { FrameClock } from '../store/frame-clock.js';
import type { Store, StoreState } from '../store/store.js';

export const StoreContext = createContext<Store | null>(null);
/** One frame clock for the page (none where there is no requestAnimationFrame, as in tests). */
const clock = typeof requestAnimationFrame === 'function' ? new FrameClock() : null;

export function useStoreObject(): Store {
  const store = useContext(StoreContext);
  if (!store) throw new Error('useStore outside <StoreContext.Provider>');
  return store;
}

/** Runs draw once per frame; returns the unsubscribe. Charts use it to setData. */
export function onFrame(draw: () => void): () => void {
  if (clock) return clock.subscribe(draw);
  const t = setInterval(draw, 33);
  return () => clearInterval(t);
}

/** Equal at the first level: the same array items or object values (Object.is). */
function shallowEqual(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a);
  const kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  return ka.every(
    (k) =>
      Object.hasOwn(b, k) &&
      Object.is((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]),
  );
}

/** A slice of the state; the component re-renders at most once per frame, and only when it changed. */
export function useStore<T>(select: (s: StoreState) => T): T {
  const store = useStoreObject();
  const selectRef = useRef(select);
  selectRef.current = select;
  const cache = useRef<{ version: number; value: T } | null>(null);
  const subscribe = useCallback(
    (notify: () => void) => {
      if (!clock) return store.subscribe(notify);
      let seen = store.state.version;
      return clock.subscribe(() => {
        if (store.state.version !== seen) {
          seen = store.state.version;
          notify();
        }
      });
    },
    [store],
  );
  // The same value (by identity) while the slice is equal: React then skips the render.
  const getSnapshot = useCallback(() => {
    const state = store.state;
    const c = cache.current;
    if (c && c.version === state.version) return c.value;
    const value = selectRef.current(state);
    if (c && shallowEqual(c.value, value)) {
      c.version = state.version;
      return c.value;
    }
    cache.current = { version: state.version, value };
    return value;
  }, [store]);
  return useSyncExternalStore(subscribe, getSnapshot);
}
