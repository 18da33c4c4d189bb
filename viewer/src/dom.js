// Small DOM helpers shared by the page's panels.

/** An element with attributes (`class`, `on*` handlers, others as attributes) and children. */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

/** A number for people: fixed digits, exponent when tiny or huge, '—' when missing. */
export const fmt = (x, digits = 3) => (x === null || x === undefined ? '—' :
  typeof x === 'number' ? (Math.abs(x) !== 0 && (Math.abs(x) < 1e-3 || Math.abs(x) >= 1e5)
    ? x.toExponential(2) : x.toFixed(digits)) : String(x));

/** A distance in m, or '—' when nothing was within range (null: infinite). */
export const metres = (x) => (x === null || x === undefined ? '— (nothing within range)' : `${fmt(x)} m`);

/** A table of [label, value] rows. */
export function table(rows) {
  const t = el('table', {});
  for (const [a, b] of rows) t.append(el('tr', {}, el('td', {}, a), el('td', {}, b)));
  return t;
}
