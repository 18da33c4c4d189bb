// The page's CSS, injected by the bundle (index.html stays a few lines).

const CSS = `
html, body { margin: 0; height: 100%; overflow: hidden; background: #eef0f3;
  font: 13px/1.35 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d2430; }
#nspg-viewer { position: fixed; inset: 0; }
#nspg-viewer canvas { display: block; }
.nspg-panel { position: absolute; background: rgba(255,255,255,0.92); border-radius: 6px;
  box-shadow: 0 1px 4px rgba(0,0,0,0.18); padding: 8px 10px; }
#nspg-info { top: 10px; left: 10px; width: 320px; max-height: calc(100% - 150px); overflow: auto; }
#nspg-info .head { display: flex; align-items: center; gap: 8px; }
#nspg-info h1 { font-size: 15px; margin: 0 0 2px; flex: 1; }
#nspg-info-toggle { font-size: 12px; cursor: pointer; white-space: nowrap; }
#nspg-info.folded { width: auto; max-width: 320px; }
#nspg-info.folded .details { display: none; }
#nspg-info .nspg-title { font-weight: 600; margin: 8px 0 2px; padding-top: 6px; border-top: 1px solid #d5dae1; }
#nspg-info .sub { color: #5a6575; margin-bottom: 6px; }
#nspg-info summary { cursor: pointer; }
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
#nspg-frame { margin-top: 6px; cursor: pointer; }
#nspg-warnings { right: 10px; bottom: 120px; width: 420px; max-height: 40%; overflow: auto;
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
#nspg-track { position: relative; height: 16px; margin: 0 8px; background: #e3e7ec; border-radius: 3px; }
#nspg-track > div { position: absolute; top: 0; height: 100%; }
#nspg-track .infeasible { background: rgba(214, 40, 40, 0.55); }
#nspg-track .split { width: 4px; margin-left: -2px; top: -4px; height: 24px; background: #1d2430;
  cursor: help; z-index: 4; }
#nspg-track .tick { width: 7px; margin-left: -3px; cursor: pointer; border-radius: 2px; font-size: 9px;
  line-height: 16px; text-align: center; color: #fff; }
#nspg-track .tick.posture { background: #1f9a48; }
#nspg-track .tick.start { background: #8a94a3; }
#nspg-track .tick.waypoint { width: 11px; margin-left: -5px; top: 2px; height: 12px; line-height: 12px;
  background: #2a6fd6; }
#nspg-track .tick.current { outline: 2px solid #1d2430; z-index: 2; }
#nspg-track .playhead { width: 2px; margin-left: -1px; top: -3px; height: 22px; background: #e07a00;
  pointer-events: none; z-index: 3; }
#nspg-banner { position: absolute; top: 10px; left: 50%; transform: translateX(-50%); padding: 6px 12px;
  background: #c21d1d; color: #fff; font-weight: 600; border-radius: 5px; max-width: 40%;
  box-shadow: 0 1px 4px rgba(0,0,0,0.25); }
#nspg-legend { margin-top: 6px; color: #5a6575; font-size: 12px; }
#nspg-error { position: absolute; inset: 30% 20% auto 20%; background: #fde8e8; padding: 16px;
  border: 2px solid #c21d1d; border-radius: 6px; font-size: 15px; }
`;

export function injectStyle() {
  const s = document.createElement('style');
  s.textContent = CSS;
  document.head.appendChild(s);
}
