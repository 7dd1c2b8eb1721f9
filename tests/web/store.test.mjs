// Unit tests (node's test runner) of the viewer's store (web/js/store.js).
import test from 'node:test';
import assert from 'node:assert/strict';
import { Store, initialPageModel } from '../../web/js/store.js';

test('set merges the patch and tells subscribers the changed keys only', () => {
  const s = new Store({ p: null, q: null, fits: [] });
  const calls = [];
  s.subscribe((model, changed) => calls.push({ p: model.p, q: model.q, changed }));
  assert.deepEqual(s.set({ p: 3, q: null }), ['p']);
  assert.deepEqual(calls, [{ p: 3, q: null, changed: ['p'] }]);
  assert.equal(s.get().p, 3);
  assert.deepEqual(s.get().fits, []); // untouched keys stay
});

test('a patch that changes nothing notifies nobody', () => {
  const fits = [{ name: 'a' }];
  const s = new Store({ fits, chosenFit: 0 });
  let n = 0;
  s.subscribe(() => n++);
  assert.deepEqual(s.set({ fits, chosenFit: 0 }), []);
  assert.equal(n, 0);
  // The same contents in a new array is a change (identity: async callbacks compare it).
  s.set({ fits: [{ name: 'a' }] });
  assert.equal(n, 1);
});

test('the model is replaced, not mutated: an earlier get() keeps its values', () => {
  const s = new Store({ p: 1 });
  const before = s.get();
  s.set({ p: 2 });
  assert.equal(before.p, 1);
  assert.equal(s.get().p, 2);
});

test('unsubscribe stops the calls', () => {
  const s = new Store({ p: 0 });
  let n = 0;
  const off = s.subscribe(() => n++);
  s.set({ p: 1 });
  off();
  s.set({ p: 2 });
  assert.equal(n, 1);
});

test('the page model starts with nothing selected and no fits', () => {
  const m = initialPageModel();
  assert.equal(m.p, null);
  assert.equal(m.q, null);
  assert.deepEqual(m.fits, []);
  assert.equal(m.chosenFit, 0);
  assert.equal(m.editing, null);
  assert.ok(m.relations instanceof Map);
  assert.notEqual(initialPageModel().palette, m.palette); // a fresh model each call
});
