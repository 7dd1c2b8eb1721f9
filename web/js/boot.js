// Start-up work that does not need the modules: a classic script in <head> that runs while the
// browser still fetches and compiles three.js (~2 MB of modules). It starts the first API requests
// (the collection; a stored session's state and mesh), so their answers are waiting when main.js
// asks (api.js takes them). (Creating the WebGL context here as well was measured: no gain, the
// GPU process start-up only moved from main.js to here.)
(() => {
  const fetches = new Map(); // "GET /path" -> Promise<Response>
  const prefetch = (path) => {
    const p = fetch(path);
    p.catch(() => {}); // a failed prefetch is retried by the page's own request
    fetches.set(`GET ${path}`, p);
  };
  window.partsynthBoot = {
    /** The prefetched response of `GET path` (once), or null. */
    take(key) {
      const p = fetches.get(key);
      fetches.delete(key);
      return p || null;
    },
  };
  prefetch('/api/collection');
  let stored = null;
  try { stored = localStorage.getItem('partsynth.session'); } catch { /* storage disabled */ }
  if (stored && /^[0-9a-f]{1,64}$/.test(stored)) {
    prefetch(`/api/sessions/${stored}`);
    prefetch(`/api/sessions/${stored}/mesh`);
  }
  performance.mark('partsynth:boot');
})();
