// The report page's style sheet and script (report_html.hpp). The page is complete without the
// script: every image comparison shows its three images side by side. The script adds, per image
// card, the tabs reference / Vulkan / heat map / side by side / slider / blink (hold the mouse
// button to see the reference), one zoom shared by every card, and the pixel inspector: under the
// pointer, both values and the band the comparison accepts there (per channel: within `steps` of
// the reference or, where the check needed it, of its alternative interpolated from the snapped
// vertex positions (oracle::cpu_shading::Options::snappedInterpolation); covered in
// both or in neither). Opened as index.html#selftest it drives those controls with synthetic
// events and writes what it saw into <body data-selftest> (tests/report reads it with
// chromium --dump-dom).
#include "report_html.hpp"

namespace testbed::report {
namespace {

/// The style sheet.
constexpr char kStyle[] = R"CSS(
:root{--bg:#0f1115;--panel:#171a21;--line:#2a2f3a;--text:#e6e6e6;--dim:#8a93a3;--good:#2f9e44;--bad:#e03131;--known:#f08c00;--zoom:1}
*{box-sizing:border-box}body{margin:0;background:var(--bg);color:var(--text);font:14px/1.45 system-ui,sans-serif}
a{color:#74c0fc}code,pre{font:12px/1.4 ui-monospace,monospace}
.banner{padding:18px 28px;border-bottom:4px solid var(--line)}.banner h1{margin:0 0 4px;font-size:26px}
.banner.pass{background:#12301c;border-color:var(--good)}.banner.fail{background:#3a1214;border-color:var(--bad)}
.banner.running{background:#1d2433;border-color:#4dabf7}.sub{margin:2px 0;color:#c9ced6}
.progress{height:10px;background:#0b0d12;border-radius:5px;overflow:hidden;margin:8px 0;max-width:600px}
.progress div{height:100%;background:#4dabf7}
table.counts{border-collapse:collapse;margin-top:10px}table.counts td,table.counts th{padding:2px 12px 2px 0;text-align:left}
nav{position:sticky;top:0;z-index:5;background:#0b0d12ee;padding:6px 28px;border-bottom:1px solid var(--line)}
.section,.failures{margin:18px 28px;padding:14px 18px;background:var(--panel);border:1px solid var(--line);border-radius:8px}
.failures{border-color:var(--bad)}.failures li{margin:3px 0}
h2{margin:0 0 8px;font-size:19px}h2 small{color:var(--dim);font-weight:normal;font-size:13px}
.note{color:var(--dim);margin:4px 0 10px}.error{color:#ff8787}
table.data,table.facts{border-collapse:collapse;margin:8px 0 4px}table.data caption{text-align:left;font-weight:600;padding:4px 0}
table.data td,table.data th,table.facts td,table.facts th{border:1px solid var(--line);padding:3px 8px;text-align:left;vertical-align:top}
table.data td{text-align:right}table.data td:first-child{text-align:left}
td.good{background:#1b4d2b;color:#b2f2bb}td.bad,.bad{background:#5c1a1d;color:#ffc9c9}td.dim{color:var(--dim)}
.cards{display:flex;flex-direction:column;gap:6px}
details.card{border:1px solid var(--line);border-radius:6px;background:#12151b}
details.card.fail{border-color:var(--bad)}details.card.known{border-color:var(--known)}
details.card summary{cursor:pointer;padding:6px 10px;display:flex;gap:8px;align-items:center;flex-wrap:wrap}
details.card .line{color:var(--dim);font-size:12px}
.badge{font-size:11px;text-transform:uppercase;padding:1px 6px;border-radius:3px;background:#333}
.badge.pass{background:var(--good)}.badge.fail{background:var(--bad)}.badge.known{background:var(--known)}
.thumb{height:36px;image-rendering:pixelated;border:1px solid var(--line)}
details.passes>summary{cursor:pointer;color:var(--dim);padding:6px 0}
.tiles{display:flex;flex-wrap:wrap;gap:6px;margin-top:6px}.tiles details.card{flex:0 0 236px}
.tiles details.card[open]{flex-basis:100%}.tiles details.card:not([open]) .line{display:none}
.tiles details.card:not([open]) summary{flex-direction:column;align-items:flex-start;gap:3px;font-size:12px}
.tiles .thumb{height:auto;width:96px}
.body{padding:4px 12px 12px}pre.cmd{background:#0b0d12;padding:6px 8px;border-radius:4px;white-space:pre-wrap;word-break:break-all}
.viewer{display:flex;flex-wrap:wrap;gap:10px;align-items:flex-start}
.viewer figure{margin:0}.viewer img,.stack img,.shot img{image-rendering:pixelated;display:block;height:auto;border:1px solid var(--line)}
figcaption{color:var(--dim);font-size:12px}
.viewer figure[data-role=alternative],.viewer figure[data-role=coverage]{display:none}
.viewer.js figure{display:none}.viewer.js.side figure[data-role=reference],.viewer.js.side figure[data-role=result],.viewer.js.side figure[data-role=heat]{display:block}
.viewer.js.reference figure[data-role=reference],.viewer.js.result figure[data-role=result],.viewer.js.heat figure[data-role=heat]{display:block}
.stack{position:relative;display:none;user-select:none}.viewer.js.slider .stack,.viewer.js.blink .stack{display:block}
.stack img.top{position:absolute;left:0;top:0}.stack input{width:100%}
.tabs{display:flex;gap:4px;margin:6px 0}.tabs button{background:#222834;color:var(--text);border:1px solid var(--line);border-radius:4px;padding:3px 9px;cursor:pointer}
.tabs button.on{background:#4dabf7;color:#000}
.inspect{font:12px ui-monospace,monospace;color:#c9ced6;min-height:2.8em;white-space:pre-wrap}
.heatscale{color:var(--dim);font-size:12px}.swatch{display:inline-block;width:12px;height:12px;vertical-align:middle;margin:0 3px 0 8px;border:1px solid #555}
.ramp{display:inline-block;width:60px;height:12px;vertical-align:middle;margin:0 3px 0 8px;background:linear-gradient(90deg,#ff0,#f00)}
.plot text{fill:#c9ced6;font-size:11px}.plot .title{font-size:13px;font-weight:600}.plot .grid{stroke:#2a2f3a}.plot .frame{fill:none;stroke:#555}
.plotbox{margin:8px 0}.wireframe svg{border:1px solid var(--line);border-radius:4px}
.pending{opacity:.6}footer{margin:18px 28px 40px;color:var(--dim)}
)CSS";

/// The script.
constexpr char kScript[] = R"JS(
'use strict';
(function () {
  const MODES = [['reference', 'Reference'], ['result', 'Vulkan'], ['heat', 'Heat map'], ['side', 'Side by side'],
                 ['slider', 'Slider'], ['blink', 'Blink']];
  let zoom = 1;
  const pixels = new Map();  // img -> ImageData
  function data(img) {
    if (!pixels.has(img)) {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      pixels.set(img, g.getImageData(0, 0, c.width, c.height));
    }
    return pixels.get(img);
  }
  function rgb(img, x, y) {
    const d = data(img), i = (y * d.width + x) * 4;
    return [d.data[i], d.data[i + 1], d.data[i + 2]];
  }
  function sizeImages() {
    document.querySelectorAll('.viewer').forEach(v => {
      const w = Number(v.dataset.width) * zoom;
      v.querySelectorAll('img').forEach(img => { img.style.width = w + 'px'; });
      v.querySelectorAll('.stack').forEach(s => { s.style.width = w + 'px'; });
    });
  }
  function setMode(v, mode) {
    MODES.forEach(([m]) => v.classList.remove(m));
    v.classList.add(mode);
    v.dataset.mode = mode;
    v.tabs.querySelectorAll('button').forEach(b => b.classList.toggle('on', b.dataset.mode === mode));
    v.top.src = v.pick('result').src;
    v.top.style.clipPath = mode === 'slider' ? 'inset(0 0 0 ' + v.range.value + '%)' : 'none';
    v.top.style.visibility = 'visible';
  }
  function inspect(v, img, event) {
    const r = img.getBoundingClientRect();
    const x = Math.floor((event.clientX - r.left) / r.width * img.naturalWidth);
    const y = Math.floor((event.clientY - r.top) / r.height * img.naturalHeight);
    if (x < 0 || y < 0 || x >= img.naturalWidth || y >= img.naturalHeight) return;
    const scale = Number(v.dataset.scale), steps = Number(v.dataset.steps);
    const gpu = rgb(v.pick('result'), x, y), ref = rgb(v.pick('reference'), x, y);
    const altImg = v.pick('alternative'), alt = altImg ? rgb(altImg, x, y) : ref;
    const clear = v.dataset.clear.split(',').map(Number);
    const names = 'RGB';
    let text = 'pixel ' + x * scale + ', ' + y * scale + '   Vulkan ' + gpu.join(' ') + '   reference ' + ref.join(' ');
    if (altImg && alt.join() !== ref.join()) text += '   alternative ' + alt.join(' ');
    if (scale > 1) {
      text += '\nstored downscaled x' + scale + ': values are averages; the band is exact at full size only';
    } else {
      const band = [0, 1, 2].map(c => {
        const lo = Math.max(0, Math.min(ref[c], alt[c]) - steps), hi = Math.min(255, Math.max(ref[c], alt[c]) + steps);
        const gap = Math.abs(ref[c] - alt[c]) > 2 * steps + 1;
        const span = gap ? '[' + Math.max(0, ref[c] - steps) + '..' + Math.min(255, ref[c] + steps) + '] or [' +
                               Math.max(0, alt[c] - steps) + '..' + Math.min(255, alt[c] + steps) + ']'
                         : '[' + lo + '..' + hi + ']';
        const ok = Math.min(Math.abs(gpu[c] - ref[c]), Math.abs(gpu[c] - alt[c])) <= steps;
        return names[c] + ' ' + span + (ok ? '' : ' (outside)');
      });
      const cov = v.pick('coverage');
      const refCovered = cov ? rgb(cov, x, y)[0] > 127 : null;
      const gpuCovered = gpu.join() !== clear.join() || (refCovered && ref.join() === clear.join());
      text += '\naccepted: ' + band.join('  ') + '   (±' + steps + ' steps of the reference or its alternative)';
      if (refCovered !== null)
        text += '\ncovered: reference ' + (refCovered ? 'yes' : 'no') + ', Vulkan ' + (gpuCovered ? 'yes' : 'no') +
                (refCovered !== gpuCovered ? '  -> a coverage mismatch' : '');
    }
    v.inspector.textContent = text;
  }
  function build(v) {
    v.pick = r => { const f = v.querySelector('figure[data-role=' + r + '] img'); return f || null; };
    v.tabs = document.createElement('div'); v.tabs.className = 'tabs';
    MODES.forEach(([m, label]) => {
      const b = document.createElement('button'); b.type = 'button'; b.textContent = label; b.dataset.mode = m;
      b.addEventListener('click', () => setMode(v, m));
      v.tabs.appendChild(b);
    });
    const stack = document.createElement('div'); stack.className = 'stack';
    const bottom = document.createElement('img'); bottom.src = v.pick('reference').src; bottom.alt = 'reference';
    v.top = document.createElement('img'); v.top.className = 'top'; v.top.alt = 'Vulkan';
    v.range = document.createElement('input'); v.range.type = 'range'; v.range.min = 0; v.range.max = 100; v.range.value = 50;
    v.range.addEventListener('input', () => { v.top.style.clipPath = 'inset(0 0 0 ' + v.range.value + '%)'; });
    stack.append(bottom, v.top, v.range);
    stack.addEventListener('pointerdown', e => { if (v.dataset.mode === 'blink' && e.target !== v.range) v.top.style.visibility = 'hidden'; });
    ['pointerup', 'pointerleave'].forEach(t => stack.addEventListener(t, () => { v.top.style.visibility = 'visible'; }));
    v.stack = stack;
    v.inspector = document.createElement('div'); v.inspector.className = 'inspect';
    v.inspector.textContent = 'move the pointer over an image: both values and the accepted band';
    v.classList.add('js');
    v.parentNode.insertBefore(v.tabs, v);
    v.appendChild(stack);
    v.parentNode.insertBefore(v.inspector, v.nextSibling);
    v.querySelectorAll('img').forEach(img => {
      const source = img === v.top || img === bottom ? null : img;
      img.addEventListener('mousemove', e => inspect(v, source || v.pick(img === bottom ? 'reference' : 'result'), e));
    });
    setMode(v, 'side');
  }
  function selfTest() {
    const problems = [];
    document.querySelectorAll('details.card').forEach(d => {
      if ((d.dataset.status === 'fail') !== d.open) problems.push(d.dataset.check + ': open=' + d.open);
    });
    const v = document.querySelector('details.fail .viewer.js') || document.querySelector('.viewer.js');
    if (!v) problems.push('no image viewer');
    else {
      for (let d = v.closest('details'); d; d = d.parentElement.closest('details')) d.open = true;
      for (const [m] of MODES) {
        v.tabs.querySelector('button[data-mode=' + m + ']').click();
        if (v.dataset.mode !== m) problems.push('tab ' + m + ' did not switch');
        const shown = r => { const f = v.querySelector('figure[data-role=' + r + ']'); return getComputedStyle(f).display !== 'none'; };
        if (m === 'reference' && (!shown('reference') || shown('result'))) problems.push('reference tab shows the wrong image');
        if (m === 'result' && (!shown('result') || shown('reference'))) problems.push('Vulkan tab shows the wrong image');
        if (m === 'heat' && !shown('heat')) problems.push('heat tab hides the heat map');
        if (m === 'side' && !(shown('reference') && shown('result') && shown('heat'))) problems.push('side by side hides an image');
        if ((m === 'slider' || m === 'blink') && getComputedStyle(v.stack).display === 'none') problems.push(m + ' hides the stack');
      }
      v.tabs.querySelector('button[data-mode=slider]').click();
      v.range.value = 30; v.range.dispatchEvent(new Event('input'));
      if (!v.top.style.clipPath.includes('30%')) problems.push('slider did not move: ' + v.top.style.clipPath);
      v.tabs.querySelector('button[data-mode=blink]').click();
      v.stack.dispatchEvent(new PointerEvent('pointerdown', {bubbles: true}));
      if (v.top.style.visibility !== 'hidden') problems.push('blink did not show the reference on press');
      v.stack.dispatchEvent(new PointerEvent('pointerup', {bubbles: true}));
      if (v.top.style.visibility !== 'visible') problems.push('blink did not come back on release');
      v.tabs.querySelector('button[data-mode=side]').click();
      const z = document.getElementById('zoom'); z.value = '4'; z.dispatchEvent(new Event('change'));
      const img = v.pick('reference');
      if (Math.abs(img.getBoundingClientRect().width - Number(v.dataset.width) * 4) > 1.5) problems.push('zoom did not apply: ' + img.getBoundingClientRect().width + ' for ' + img.style.width);
      const r = img.getBoundingClientRect();
      img.dispatchEvent(new MouseEvent('mousemove', {clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true}));
      if (!v.inspector.textContent.includes('reference ')) problems.push('the inspector showed nothing');
      if (Number(v.dataset.scale) === 1 && !v.inspector.textContent.includes('accepted')) problems.push('the inspector showed no band');
    }
    document.body.dataset.selftest = problems.length ? 'FAIL: ' + problems.join('; ') : 'PASS';
  }
  const errors = [];
  window.addEventListener('error', e => errors.push(String(e.message)));
  document.addEventListener('securitypolicyviolation', e => errors.push('CSP: ' + e.blockedURI));
  document.getElementById('zoom').addEventListener('change', e => { zoom = Number(e.target.value); sizeImages(); });
  window.addEventListener('load', () => {
    document.querySelectorAll('.viewer').forEach(build);
    sizeImages();
    if (location.hash === '#selftest') {
      try { selfTest(); } catch (e) { document.body.dataset.selftest = 'FAIL: ' + e; }
      if (errors.length) document.body.dataset.selftest += ' errors: ' + errors.join('; ');
    }
  });
})();
)JS";

}  // namespace

const char* pageStyle() { return kStyle; }

const char* pageScript() { return kScript; }

}  // namespace testbed::report
