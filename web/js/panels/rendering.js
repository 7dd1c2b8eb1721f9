// Rendering panel (thesis §5.4, first panel): what the model viewer shows.
export function setupRenderingPanel(viewer) {
  const ids = { labels: 'show-labels', obbs: 'show-obbs', contacts: 'show-contacts',
    wireframe: 'show-wireframe', preview: 'show-preview' };
  const read = () => Object.fromEntries(Object.entries(ids).map(([k, id]) => [k, document.getElementById(id).checked]));
  for (const id of Object.values(ids))
    document.getElementById(id).addEventListener('change', () => viewer.setFlags(read()));
  viewer.setFlags(read());
}
