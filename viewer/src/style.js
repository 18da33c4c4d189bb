// The page's CSS, injected by the bundle (index.html stays a few lines).

const CSS = `
html, body { margin: 0; height: 100%; overflow: hidden; background: #eef0f3;
  font: 13px/1.35 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d2430; }
#nspg-viewer { position: fixed; inset: 0; }
#nspg-viewer canvas { display: block; }
.nspg-panel { position: absolute; background: rgba(255,255,255,0.92); border-radius: 6px;
  box-shadow: 0 1px 4px rgba(0,0,0,0.18); padding: 8px 10px; }
#nspg-info { top: 10px; left: 10px; width: 330px; max-height: calc(100% - 120px); overflow: auto; }
#nspg-info h1 { font-size: 15px; margin: 0 0 2px; }
#nspg-info .sub { color: #5a6575; margin-bottom: 6px; }
#nspg-info table { border-collapse: collapse; width: 100%; }
#nspg-info td { padding: 1px 4px 1px 0; vertical-align: top; }
#nspg-info td:first-child { color: #5a6575; white-space: nowrap; }
.nspg-ok { color: #13803c; font-weight: 600; }
.nspg-fail { color: #c21d1d; font-weight: 600; }
.nspg-message { margin-top: 6px; padding: 5px 7px; background: #fde8e8; border-left: 3px solid #c21d1d;
  white-space: pre-wrap; word-break: break-word; }
.nspg-collisions { margin-top: 6px; padding: 5px 7px; background: #fff1e0; border-left: 3px solid #e07a00; }
#nspg-controls { top: 10px; right: 10px; width: 215px; }
#nspg-controls label { display: block; cursor: pointer; margin: 2px 0; }
#nspg-warnings { right: 10px; bottom: 92px; width: 420px; max-height: 40%; overflow: auto;
  background: #fff6d6; border-left: 4px solid #d49b00; }
#nspg-warnings h2 { font-size: 13px; margin: 0 0 4px; }
#nspg-warnings li { word-break: break-all; }
#nspg-timeline { left: 10px; right: 10px; bottom: 10px; display: flex; flex-direction: column; gap: 5px; }
#nspg-timeline .row { display: flex; align-items: center; gap: 8px; }
#nspg-timeline button { min-width: 74px; height: 28px; font-size: 14px; cursor: pointer; }
#nspg-slider { flex: 1; }
#nspg-step-label { min-width: 250px; font-variant-numeric: tabular-nums; }
#nspg-ticks { display: flex; gap: 1px; height: 12px; margin: 0 2px; }
#nspg-ticks div { flex: 1; cursor: pointer; background: #33b35a; border-radius: 2px; }
#nspg-ticks div.fail { background: #d62828; }
#nspg-ticks div.start { background: #8a94a3; }
#nspg-ticks div.current { outline: 2px solid #1d2430; }
#nspg-legend { margin-top: 6px; color: #5a6575; font-size: 12px; }
#nspg-error { position: absolute; inset: 30% 20% auto 20%; background: #fde8e8; padding: 16px;
  border: 2px solid #c21d1d; border-radius: 6px; font-size: 15px; }
`;

export function injectStyle() {
  const s = document.createElement('style');
  s.textContent = CSS;
  document.head.appendChild(s);
}
