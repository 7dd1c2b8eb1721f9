// The page's model in one place: the controllers (web/js/controllers/) read it with get() and
// change it only with set(), which tells the subscribers which keys changed. No DOM: node's test
// runner checks it (tests/web/store.test.mjs).

/** The viewer's model: what the page shows besides the session state the server owns. */
export function initialPageModel() {
  return {
    collection: null, // GET /api/collection?shapes=none
    shapes: null, // the collection's shapes, paged (shape_index.js)
    palette: [], // label index -> color
    relations: new Map(), // relation name -> relation
    p: null, // selected part (may be picked before q)
    q: null,
    fits: [], // the k best fits shown
    chosenFit: 0, // index into fits of the previewed fit
    editing: null, // null | 'gizmo' | 'copy'
  };
}

export class Store {
  constructor(initial) {
    this._state = { ...initial };
    this._listeners = new Set();
  }

  /** The current model (read-only by convention: change it with set()). */
  get() {
    return this._state;
  }

  /**
   * Replace the keys of `patch` (a shallow merge). Subscribers are called once with the new model
   * and the keys whose value changed (compared with ===); nothing happens when none did.
   */
  set(patch) {
    const changed = Object.keys(patch).filter((k) => this._state[k] !== patch[k]);
    if (!changed.length) return changed;
    this._state = { ...this._state, ...patch };
    for (const fn of [...this._listeners]) fn(this._state, changed);
    return changed;
  }

  /** Call fn(model, changedKeys) after every change; returns the function that unsubscribes. */
  subscribe(fn) {
    this._listeners.add(fn);
    return () => this._listeners.delete(fn);
  }
}
