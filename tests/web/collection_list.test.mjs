// Unit tests (node's test runner) of the collection list's windowing (web/js/panels/collection.js):
// which rows of a long list are in the page for a scroll position.
import test from 'node:test';
import assert from 'node:assert/strict';
import { visibleRange, ROW_HEIGHT } from '../../web/js/panels/collection.js';

test('the top of a long list: the rows in view and the overscan below', () => {
  // 180 px = 5 rows of 36 px; 8 rows of overscan either side.
  assert.deepEqual(visibleRange(10000, 0, 180, 36, 8), { first: 0, last: 13 });
});

test('the middle of the list: overscan on both sides', () => {
  const top = 5000 * 36 + 10; // row 5000 partly scrolled out
  assert.deepEqual(visibleRange(10000, top, 180, 36, 8), { first: 4992, last: 5014 });
});

test('the end of the list stops at the last row', () => {
  const top = 10000 * 36 - 180;
  const r = visibleRange(10000, top, 180, 36, 8);
  assert.equal(r.last, 10000);
  assert.equal(r.first, 9995 - 8);
});

test('short and empty lists render every row or none', () => {
  assert.deepEqual(visibleRange(3, 0, 180), { first: 0, last: 3 });
  assert.deepEqual(visibleRange(0, 0, 180), { first: 0, last: 0 });
  assert.deepEqual(visibleRange(3, 500, 180), { first: 3, last: 3 }); // scrolled past a list that shrank
});

test('the default row height is the stylesheet\'s', () => {
  assert.equal(ROW_HEIGHT, 36);
});
