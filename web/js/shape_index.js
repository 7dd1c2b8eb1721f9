// The collection's shapes, a page at a time (GET /api/shapes?offset=&limit=, docs/API.md "Shapes,
// paged"): the page loads the first page with the collection and the pages the list scrolls to;
// fill() then reads the rest in the background, so name lookups and the list filter cover the
// whole collection a moment after the page is shown. At 10,000 shapes the entries are about a
// megabyte of JSON, which the first paint no longer waits for. No DOM: node's test runner checks
// it (tests/web/shape_index.test.mjs).

/** Entries per request (the server allows 1–1,000). */
export const PAGE_SIZE = 500;

export class ShapeIndex {
  /**
   * @param total the number of shapes (the collection answer's shape_count)
   * @param fetchPage (offset, limit) -> Promise of the /api/shapes answer {total, shapes}
   */
  constructor(total, fetchPage, { pageSize = PAGE_SIZE } = {}) {
    this.total = total;
    this.fetchPage = fetchPage;
    this.pageSize = pageSize;
    this.entries = new Array(total); // sparse until every page is in
    this.byName = new Map();
    this.loadedCount = 0;
    this.pages = new Map(); // page number -> Promise (pending or done)
    this.listeners = new Set();
  }

  /** The shape at collection index `i`, or undefined while its page is not in. */
  at(i) {
    return this.entries[i];
  }

  /** The loaded shape called `name`, or undefined (unknown, or its page is not in yet). */
  named(name) {
    return this.byName.get(name);
  }

  /** True once every page is in. */
  get complete() {
    return this.loadedCount >= this.total;
  }

  /** The loaded shapes in index order. */
  loaded() {
    return this.entries.filter(Boolean); // skips the holes
  }

  /** Call fn() after each page comes in; returns the function that unsubscribes. */
  onChange(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Load the pages covering indices [first, last); resolves when they are in. */
  ensure(first, last) {
    const from = Math.max(0, Math.floor(first / this.pageSize));
    const to = Math.ceil(Math.min(last, this.total) / this.pageSize);
    const waits = [];
    for (let p = from; p < to; ++p) waits.push(this._page(p));
    return Promise.all(waits);
  }

  /** Load every page still missing, one request at a time (the page stays responsive). */
  async fill() {
    const pages = Math.ceil(this.total / this.pageSize);
    for (let p = 0; p < pages; ++p) await this._page(p);
  }

  /** Take page `p`'s answer, fetched by the caller (the first page, with the collection). */
  seed(p, answer) {
    this._take(answer);
    this.pages.set(p, Promise.resolve());
  }

  _take(answer) {
    for (const s of answer.shapes || []) {
      if (!(s.index >= 0 && s.index < this.total) || this.entries[s.index]) continue;
      this.entries[s.index] = s;
      this.byName.set(s.name, s);
      ++this.loadedCount;
    }
    for (const fn of [...this.listeners]) fn(this);
  }

  _page(p) {
    let pending = this.pages.get(p);
    if (!pending) {
      pending = this.fetchPage(p * this.pageSize, this.pageSize).then((answer) => this._take(answer));
      // A failed page is asked for again the next time it is needed.
      pending.catch(() => this.pages.delete(p));
      this.pages.set(p, pending);
    }
    return pending;
  }
}
