// The only bridge from the store to React: useSyncExternalStore, notified at most once a frame.
import { createContext, useCallback, useContext, useSyncExternalStore } from 'react';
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

/** A slice of the state; the component re-renders at most once per frame (~30 Hz). */
export function useStore<T>(select: (s: StoreState) => T): T {
  const store = useStoreObject();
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
  return select(useSyncExternalStore(subscribe, store.getState));
}
