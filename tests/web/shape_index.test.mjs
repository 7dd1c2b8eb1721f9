// Unit tests (node's test runner) of the paged shape index (web/js/shape_index.js): which pages
// it asks /api/shapes for, what it knows before and after, and a failed page asked again.
import test from 'node:test';
import assert from 'node:assert/strict';
import { ShapeIndex, PAGE_SIZE } from '../../web/js/shape_index.js';

/** A fake GET /api/shapes over `total` shapes "s0".."s{total-1}" that records its requests. */
function fakeServer(total) {
  const calls = [];
  const fetchPage = async (offset, limit) => {
    calls.push([offset, limit]);
    const shapes = [];
    for (let i = offset; i < Math.min(total, offset + limit); ++i) shapes.push({ index: i, name: `s${i}` });
    return { total, offset, limit, shapes };
  };
  return { calls, fetchPage };
}

test('rows in view load their pages only, each page once', async () => {
  const srv = fakeServer(1050);
  const idx = new ShapeIndex(1050, srv.fetchPage, { pageSize: 100 });
  assert.equal(idx.at(0), undefined);
  await idx.ensure(95, 210); // pages 0, 1, 2
  assert.deepEqual(srv.calls, [[0, 100], [100, 100], [200, 100]]);
  assert.equal(idx.at(95).name, 's95');
  assert.equal(idx.at(299).name, 's299');
  assert.equal(idx.at(300), undefined);
  assert.equal(idx.named('s150').index, 150);
  assert.equal(idx.named('s900'), undefined);
  assert.equal(idx.complete, false);
  await Promise.all([idx.ensure(0, 50), idx.ensure(150, 160)]); // already in: no request
  assert.equal(srv.calls.length, 3);
});

test('the last page is short and a range past the end asks for nothing more', async () => {
  const srv = fakeServer(1050);
  const idx = new ShapeIndex(1050, srv.fetchPage, { pageSize: 100 });
  await idx.ensure(1040, 5000);
  assert.deepEqual(srv.calls, [[1000, 100]]);
  assert.equal(idx.at(1049).name, 's1049');
  assert.equal(idx.loaded().length, 50);
});

test('fill reads every missing page in order, one at a time, and tells the listeners', async () => {
  const srv = fakeServer(250);
  const idx = new ShapeIndex(250, srv.fetchPage, { pageSize: 100 });
  idx.seed(0, await srv.fetchPage(0, 100)); // the first page, fetched with the collection
  srv.calls.length = 0;
  let changes = 0;
  idx.onChange(() => ++changes);
  await idx.fill();
  assert.deepEqual(srv.calls, [[100, 100], [200, 100]]);
  assert.equal(changes, 2);
  assert.equal(idx.complete, true);
  assert.deepEqual(idx.loaded().map((s) => s.index), [...Array(250).keys()]);
});

test('a page that failed is asked for again', async () => {
  let fail = true;
  const srv = fakeServer(300);
  const idx = new ShapeIndex(300, (o, l) => {
    if (fail) { fail = false; return Promise.reject(new Error('HTTP 503')); }
    return srv.fetchPage(o, l);
  }, { pageSize: 100 });
  await assert.rejects(idx.ensure(0, 10), /503/);
  assert.equal(idx.at(0), undefined);
  await idx.ensure(0, 10);
  assert.equal(idx.at(0).name, 's0');
});

test('the default page is within the server\'s limit (1–1,000)', () => {
  assert.ok(PAGE_SIZE >= 1 && PAGE_SIZE <= 1000);
});
