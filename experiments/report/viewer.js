// mpteb report: the summary page (data/summary.js sets MPTEB_SUMMARY) and
// the episode player (data/episode_<run>.js sets MPTEB_EPISODE).  Plain
// JavaScript, no network: the pages work from file://.
'use strict';

(function () {
  // Colours, shared by the drawing and the legend.
  const C = {
    robot: '#1f5fbf',
    robotHeading: '#0a1f40',
    robotPath: '#1f5fbf',
    band: '#d62728',
    wall: '#444444',
    obstacle: '#a8a8a8',
    door: '#8d6e63',
    goal: '#2e9e44',
    start: '#1f5fbf',
    grid: '#ececec',
    axis: '#333333',
  };
  // People, by their order in trajectory.csv; none is the robot's blue or
  // the band's red.
  const PEOPLE = ['#ef8a17', '#8e44ad', '#8c564b', '#e377c2', '#17a2b8',
                  '#a0a020', '#6d6d6d', '#f2b701'];
  const MAIN_METRICS = ['success', 'collisions', 'timeout', 'total_time_s',
                        'path_length_m', 'min_hr_center_m', 'personal_time_s',
                        'mean_planning_ms'];

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'text') e.textContent = v;
      else if (k === 'class') e.className = v;
      else e.setAttribute(k, v);
    }
    for (const c of children || []) {
      e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
    }
    return e;
  }

  function fmt(x, digits) {
    if (x === null || x === undefined || Number.isNaN(x)) return '\u2013';
    if (typeof x !== 'number') return String(x);
    if (Number.isInteger(x) && Math.abs(x) < 1e6) return String(x);
    return Number(x.toPrecision(digits || 4)).toString();
  }

  // Markdown's inline code marks, dropped for display.
  function plain(text) { return String(text).replace(/`/g, ''); }

  function dataTable(header, rows) {
    const table = el('table', {class: 'data'});
    table.appendChild(el('thead', {}, [el('tr', {},
        header.map((h) => el('th', {text: plain(h)})))]));
    const body = el('tbody');
    for (const row of rows) {
      body.appendChild(el('tr', {}, row.map((cell) => {
        if (cell instanceof Node) return el('td', {}, [cell]);
        const numeric = typeof cell === 'number';
        return el('td', {class: numeric ? 'num' : '', text:
            numeric ? fmt(cell) : plain(cell)});
      })));
    }
    table.appendChild(body);
    return el('div', {class: 'scroll'}, [table]);
  }

  // ---------------------------------------------------------------- summary

  function showSummary(s, root) {
    const kindName = {episode: 'Episode', experiment: 'Experiment',
                      table: 'Table 1'}[s.kind] || s.kind;
    let title = kindName + ' ' + s.folder;
    if (s.kind !== 'episode' && s.blocks.length > 0 &&
        s.blocks[0].h !== undefined) {
      title = plain(s.blocks[0].h);  // "Experiment <name>", "Table 1 ..."
    }
    if (s.kind === 'episode' && s.metrics) {
      title = 'Episode ' + s.metrics.scenario + ' / ' + s.metrics.planner +
              ' / seed ' + s.metrics.seed;
    }
    document.title = title + ' \u2013 mpteb report';
    document.getElementById('title').textContent = title;
    const players = s.episodes.filter((e) => e.page).length;
    document.getElementById('subtitle').textContent =
        'folder ' + s.folder + ': ' + s.episodes.length + ' episode' +
        (s.episodes.length === 1 ? '' : 's') + ', ' + players +
        ' with a player';

    if (s.kind === 'episode') {
      const e = s.episodes[0];
      root.appendChild(el('p', {}, [e.page ?
          el('a', {class: 'open-player', href: e.page,
                   text: 'Open the player \u25b6'}) :
          el('span', {class: 'muted', text: 'No player: ' + e.note})]));
      // The metrics beside the episode's figure.
      const row = el('div', {class: 'columns'});
      const left = el('div');
      const right = el('div');
      row.appendChild(left);
      row.appendChild(right);
      root.appendChild(row);
      if (s.metrics) showEpisodeMetrics(s.metrics, left);
      showFigures(s.figures, right);
      return;
    } else {
      root.appendChild(el('h2', {text: 'Summary (' + s.markdown + ')'}));
      if (s.blocks.length === 0) {
        root.appendChild(el('p', {class: 'muted', text:
            s.markdown + ' is missing'}));
      }
      for (const b of s.blocks) {
        // The file's title is the page's already.
        if (b.h !== undefined && plain(b.h) !== title) {
          root.appendChild(el('h3', {text: plain(b.h)}));
        }
        if (b.p !== undefined) root.appendChild(el('p', {text: plain(b.p)}));
        if (b.table) root.appendChild(dataTable(b.table.header, b.table.rows));
      }
      showRuns(s, root);
    }
    showFigures(s.figures, root);
  }

  function showFigures(figures, root) {
    if (figures.length === 0) return;
    root.appendChild(el('h2', {text: 'Figures'}));
    for (const f of figures) {
      root.appendChild(el('figure', {}, [
        el('a', {href: f.src}, [el('img', {src: f.src, alt: f.name})]),
        el('figcaption', {text: f.name})]));
    }
  }

  function showEpisodeMetrics(m, root) {
    const skip = new Set(['planner', 'scenario', 'seed', 'robot_limits',
                          'robot_limit_disagreements']);
    root.appendChild(el('h2', {text: 'Metrics (metrics.json)'}));
    const rows = Object.entries(m).filter(([k]) => !skip.has(k))
        .map(([k, v]) => [k, v === null ? '\u2013' : v]);
    root.appendChild(dataTable(['metric', 'value'], rows));
    if (m.robot_limits) {
      root.appendChild(el('h2', {text: 'The robot the planner drove'}));
      root.appendChild(dataTable(['limit', 'value', 'unit', 'from'],
          Object.entries(m.robot_limits).map(([k, l]) =>
              [k, l.value, l.unit, l.from])));
    }
    for (const note of m.robot_limit_disagreements || []) {
      root.appendChild(el('p', {class: 'muted', text: 'note: ' + note}));
    }
  }

  function showRuns(s, root) {
    root.appendChild(el('h2', {text: 'Episodes (runs.csv)'}));
    const tools = el('div', {class: 'runs-tools'});
    const filter = el('input', {type: 'search', placeholder:
        'filter rows, e.g. corridor mpteb', size: '32'});
    const all = el('input', {type: 'checkbox', id: 'all-metrics'});
    tools.appendChild(filter);
    tools.appendChild(el('label', {}, [all, ' every metric']));
    root.appendChild(tools);
    const holder = el('div');
    root.appendChild(holder);
    const render = () => {
      const shown = [];
      s.metric_names.forEach((name, i) => {
        if (all.checked || MAIN_METRICS.includes(name)) shown.push(i);
      });
      const words = filter.value.toLowerCase().split(/\s+/).filter((w) => w);
      const header = ['player', 'run', 'scenario', 'variant', 'planner',
                      'predictor', 'perception', 'seed']
          .concat(shown.map((i) => s.metric_names[i]));
      const rows = [];
      for (const e of s.episodes) {
        const text = e.keys.join(' ').toLowerCase();
        if (!words.every((w) => text.includes(w))) continue;
        const link = e.page ? el('a', {href: e.page, text: 'play \u25b6',
                                       title: e.name}) :
                              el('span', {class: 'muted', text: e.note});
        rows.push([link, e.run].concat(e.keys,
                                       shown.map((i) => e.metrics[i])));
      }
      holder.replaceChildren(dataTable(header, rows));
    };
    filter.addEventListener('input', render);
    all.addEventListener('change', render);
    render();
  }

  // ----------------------------------------------------------------- player

  // Index of the last element of the increasing array `a` at or before x
  // (-1 when x is before the first).
  function atOrBefore(a, x) {
    let lo = 0;
    let hi = a.length - 1;
    let best = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= x + 1e-9) {
        best = mid;
        lo = mid + 1;
      } else {
        hi = mid - 1;
      }
    }
    return best;
  }

  // A tick spacing of 1, 2 or 5 x 10^k giving about `count` ticks.
  function niceStep(range, count) {
    const raw = range / Math.max(1, count);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) {
      if (m * p >= raw) return m * p;
    }
    return 10 * p;
  }

  class Player {
    constructor(d) {
      this.d = d;
      this.canvas = document.getElementById('world');
      this.ctx = this.canvas.getContext('2d');
      this.cycles = d.cycles;
      this.traj = d.trajectory;
      this.world = d.world;
      this.people = this.traj ? this.traj.people : [];
      this.personColour = new Map();
      this.people.forEach((p, i) => {
        this.personColour.set(p.id, PEOPLE[i % PEOPLE.length]);
      });
      this.robotRadius = (this.world && this.world.robot.radius) ||
          (d.metrics && d.metrics.robot_radius_m) || 0.2;
      this.personRadius = new Map();
      for (const p of (this.world ? this.world.people : [])) {
        this.personRadius.set(p.id, p.radius);
      }
      const times = this.traj ? this.traj.t : this.cycles.t;
      this.t0 = Math.min(times[0], this.cycles.t[0]);
      this.t1 = Math.max(times[times.length - 1],
                         this.cycles.t[this.cycles.t.length - 1]);
      this.t = this.t0;
      this.playing = false;
      this.speed = 1;
      this.computeBounds();
    }

    computeBounds() {
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      const add = (x, y) => {
        if (x === null || y === null || !isFinite(x) || !isFinite(y)) return;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x);
        y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      };
      const w = this.world;
      if (w) {
        if (w.bounds) { add(w.bounds.min[0], w.bounds.min[1]);
                        add(w.bounds.max[0], w.bounds.max[1]); }
        add(w.robot.start[0], w.robot.start[1]);
        if (w.robot.goal) add(w.robot.goal[0], w.robot.goal[1]);
      }
      const src = this.traj || this.cycles;
      for (let i = 0; i < src.x.length; ++i) add(src.x[i], src.y[i]);
      for (const p of this.people) {
        for (let i = 0; i < p.x.length; ++i) add(p.x[i], p.y[i]);
      }
      if (!isFinite(x0)) { x0 = -1; y0 = -1; x1 = 1; y1 = 1; }
      const pad = 0.5;
      this.bounds = {x0: x0 - pad, y0: y0 - pad, x1: x1 + pad, y1: y1 + pad};
    }

    // Canvas size from the page's width and the world's aspect; world ->
    // CSS pixel transform with margins for the axes.
    layout() {
      const b = this.bounds;
      const margin = {l: 54, r: 14, t: 14, b: 48};
      const width = Math.max(320, this.canvas.parentElement.clientWidth - 2);
      const aspect = (b.y1 - b.y0) / (b.x1 - b.x0);
      const height = Math.min(760, Math.max(300,
          (width - margin.l - margin.r) * aspect + margin.t + margin.b));
      const dpr = window.devicePixelRatio || 1;
      this.canvas.style.width = width + 'px';
      this.canvas.style.height = height + 'px';
      this.canvas.width = Math.round(width * dpr);
      this.canvas.height = Math.round(height * dpr);
      this.dpr = dpr;
      this.cssWidth = width;
      this.cssHeight = height;
      const sx = (width - margin.l - margin.r) / (b.x1 - b.x0);
      const sy = (height - margin.t - margin.b) / (b.y1 - b.y0);
      this.scale = Math.min(sx, sy);
      const plotW = (b.x1 - b.x0) * this.scale;
      const plotH = (b.y1 - b.y0) * this.scale;
      this.ox = margin.l + (width - margin.l - margin.r - plotW) / 2;
      this.oy = margin.t + (height - margin.t - margin.b - plotH) / 2 + plotH;
      this.plot = {x: this.ox, y: this.oy - plotH, w: plotW, h: plotH};
    }

    // World metres -> CSS pixels of the canvas (y up).
    toCanvas(x, y) {
      return [this.ox + (x - this.bounds.x0) * this.scale,
              this.oy - (y - this.bounds.y0) * this.scale];
    }

    trajIndex() { return this.traj ? atOrBefore(this.traj.t, this.t) : -1; }
    cycleIndex() { return atOrBefore(this.cycles.t, this.t); }

    // The robot's pose at t: trajectory.csv's step at or before t (else the
    // cycle's).
    robotPose() {
      const i = this.trajIndex();
      if (i >= 0) return {x: this.traj.x[i], y: this.traj.y[i],
                          theta: this.traj.theta[i]};
      const c = Math.max(0, this.cycleIndex());
      return {x: this.cycles.x[c], y: this.cycles.y[c],
              theta: this.cycles.theta[c]};
    }

    draw() {
      const ctx = this.ctx;
      ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(0, 0, this.cssWidth, this.cssHeight);
      this.drawAxes();
      ctx.save();
      ctx.beginPath();
      ctx.rect(this.plot.x, this.plot.y, this.plot.w, this.plot.h);
      ctx.clip();
      this.drawWorld();
      const ti = this.trajIndex();
      const ci = this.cycleIndex();
      this.drawPaths(ti);
      if (ci >= 0 && this.d.bands) this.drawBands(this.d.bands[ci], ci);
      this.drawPeople(ti);
      this.drawRobot();
      ctx.restore();
      this.drawScaleBar();
      this.canvas.dataset.drawnT = this.t.toFixed(3);
    }

    drawAxes() {
      const ctx = this.ctx;
      const b = this.bounds;
      const step = niceStep(Math.max(b.x1 - b.x0, b.y1 - b.y0), 10);
      this.tickStep = step;
      ctx.lineWidth = 1;
      ctx.font = '12px system-ui, sans-serif';
      ctx.fillStyle = C.axis;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      const p = this.plot;
      const label = (v) => Number(v.toFixed(6)).toString();
      for (let x = Math.ceil(b.x0 / step) * step; x <= b.x1 + 1e-9; x += step) {
        const [cx] = this.toCanvas(x, 0);
        ctx.strokeStyle = C.grid;
        ctx.beginPath(); ctx.moveTo(cx, p.y); ctx.lineTo(cx, p.y + p.h);
        ctx.stroke();
        ctx.strokeStyle = C.axis;
        ctx.beginPath(); ctx.moveTo(cx, p.y + p.h); ctx.lineTo(cx, p.y + p.h + 5);
        ctx.stroke();
        ctx.fillText(label(x), cx, p.y + p.h + 7);
      }
      ctx.textAlign = 'right';
      ctx.textBaseline = 'middle';
      for (let y = Math.ceil(b.y0 / step) * step; y <= b.y1 + 1e-9; y += step) {
        const [, cy] = this.toCanvas(0, y);
        ctx.strokeStyle = C.grid;
        ctx.beginPath(); ctx.moveTo(p.x, cy); ctx.lineTo(p.x + p.w, cy);
        ctx.stroke();
        ctx.strokeStyle = C.axis;
        ctx.beginPath(); ctx.moveTo(p.x - 5, cy); ctx.lineTo(p.x, cy);
        ctx.stroke();
        ctx.fillText(label(y), p.x - 7, cy);
      }
      ctx.strokeStyle = C.axis;
      ctx.strokeRect(p.x, p.y, p.w, p.h);
      ctx.textAlign = 'center';
      ctx.textBaseline = 'bottom';
      ctx.fillText('x [m]', p.x + p.w / 2, this.cssHeight - 4);
      ctx.save();
      ctx.translate(13, p.y + p.h / 2);
      ctx.rotate(-Math.PI / 2);
      ctx.textBaseline = 'middle';
      ctx.fillText('y [m]', 0, 0);
      ctx.restore();
    }

    drawScaleBar() {
      const ctx = this.ctx;
      const length = this.tickStep;
      const px = length * this.scale;
      // Below the plot's lower right corner, clear of the walls.
      const x = this.plot.x + this.plot.w - px;
      const y = this.plot.y + this.plot.h + 34;
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(x, y - 4); ctx.lineTo(x, y); ctx.lineTo(x + px, y);
      ctx.lineTo(x + px, y - 4);
      ctx.stroke();
      ctx.fillStyle = '#000';
      ctx.font = '12px system-ui, sans-serif';
      ctx.textAlign = 'right';
      ctx.textBaseline = 'bottom';
      ctx.fillText('scale: ' + Number(length.toFixed(6)) + ' m', x - 6, y + 2);
    }

    drawWorld() {
      const ctx = this.ctx;
      const w = this.world;
      if (!w) return;
      for (const o of w.obstacles) {
        ctx.fillStyle = C.obstacle;
        ctx.strokeStyle = C.wall;
        if (o.type === 'segment') {
          ctx.lineWidth = 3;
          ctx.beginPath();
          ctx.moveTo(...this.toCanvas(o.from[0], o.from[1]));
          ctx.lineTo(...this.toCanvas(o.to[0], o.to[1]));
          ctx.stroke();
        } else if (o.type === 'polygon') {
          ctx.lineWidth = 1;
          ctx.beginPath();
          o.vertices.forEach((v, i) => {
            const [cx, cy] = this.toCanvas(v[0], v[1]);
            if (i === 0) ctx.moveTo(cx, cy); else ctx.lineTo(cx, cy);
          });
          ctx.closePath();
          ctx.fill();
          ctx.stroke();
        } else if (o.type === 'circle' || o.type === 'point') {
          const [cx, cy] = this.toCanvas(o.position[0], o.position[1]);
          ctx.lineWidth = 1;
          ctx.beginPath();
          ctx.arc(cx, cy, Math.max(2, (o.radius || 0) * this.scale), 0,
                  2 * Math.PI);
          ctx.fill();
          ctx.stroke();
        }
      }
      for (const door of w.doors) {
        if (!door.open) continue;  // a closed door is among the obstacles
        ctx.strokeStyle = C.door;
        ctx.lineWidth = 2;
        ctx.setLineDash([6, 4]);
        ctx.beginPath();
        ctx.moveTo(...this.toCanvas(door.from[0], door.from[1]));
        ctx.lineTo(...this.toCanvas(door.to[0], door.to[1]));
        ctx.stroke();
        ctx.setLineDash([]);
      }
      const r = w.robot;
      if (r.goal) {
        const [gx, gy] = this.toCanvas(r.goal[0], r.goal[1]);
        ctx.strokeStyle = C.goal;
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(gx, gy, Math.max(4, r.goal_tolerance * this.scale), 0,
                2 * Math.PI);
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(gx - 6, gy - 6); ctx.lineTo(gx + 6, gy + 6);
        ctx.moveTo(gx - 6, gy + 6); ctx.lineTo(gx + 6, gy - 6);
        ctx.stroke();
      }
      const [sx, sy] = this.toCanvas(r.start[0], r.start[1]);
      ctx.strokeStyle = C.start;
      ctx.lineWidth = 1.5;
      ctx.setLineDash([3, 3]);
      ctx.beginPath();
      ctx.arc(sx, sy, Math.max(3, this.robotRadius * this.scale), 0,
              2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }

    // A polyline through (xs[i], ys[i]) for i in [from, to], broken where a
    // value is null (a person absent from a replay).
    polyline(xs, ys, from, to) {
      const ctx = this.ctx;
      ctx.beginPath();
      let pen = false;
      for (let i = from; i <= to; ++i) {
        if (xs[i] === null || ys[i] === null) { pen = false; continue; }
        const [cx, cy] = this.toCanvas(xs[i], ys[i]);
        if (pen) ctx.lineTo(cx, cy); else ctx.moveTo(cx, cy);
        pen = true;
      }
      ctx.stroke();
    }

    drawPaths(ti) {
      const ctx = this.ctx;
      ctx.lineJoin = 'round';
      if (ti < 0) return;
      ctx.lineWidth = 1.5;
      for (const p of this.people) {
        ctx.strokeStyle = this.personColour.get(p.id);
        this.polyline(p.x, p.y, 0, ti);
      }
      ctx.strokeStyle = C.robotPath;
      ctx.lineWidth = 2;
      this.polyline(this.traj.x, this.traj.y, 0, ti);
    }

    // The person a track of cycle `ci` follows: the one nearest to its
    // first predicted point at that point's time, within 1.5 m.  Under
    // simulated perception track ids are the tracker's, not the people's.
    trackPerson(track, ci) {
      if (!this.traj || track.t.length === 0 || track.samples.length === 0) {
        return this.personColour.has(track.id) ? track.id : null;
      }
      const i = atOrBefore(this.traj.t, this.cycles.t[ci] + track.t[0]);
      let best = null;
      let bestDistance = 1.5;
      for (const p of this.people) {
        if (i < 0 || p.x[i] === null) continue;
        const d = Math.hypot(p.x[i] - track.samples[0][0],
                             p.y[i] - track.samples[0][1]);
        if (d < bestDistance) { best = p.id; bestDistance = d; }
      }
      return best;
    }

    drawBands(c, ci) {
      const ctx = this.ctx;
      // Every predicted future of every track the planner was given, in
      // the colour of the person it follows (grey: nobody near).
      ctx.lineWidth = 1;
      ctx.setLineDash([4, 3]);
      for (const p of c.people) {
        const person = this.trackPerson(p, ci);
        const colour = person === null ? '#555' :
                                         this.personColour.get(person);
        ctx.strokeStyle = colour;
        ctx.fillStyle = colour;
        ctx.globalAlpha = 0.75;
        for (const s of p.samples) {
          ctx.beginPath();
          for (let j = 0; j + 1 < s.length; j += 2) {
            const [cx, cy] = this.toCanvas(s[j], s[j + 1]);
            if (j === 0) ctx.moveTo(cx, cy); else ctx.lineTo(cx, cy);
          }
          ctx.stroke();
          if (s.length >= 2) {
            const [ex, ey] = this.toCanvas(s[s.length - 2], s[s.length - 1]);
            ctx.beginPath();
            ctx.arc(ex, ey, 2.5, 0, 2 * Math.PI);
            ctx.fill();
          }
        }
        ctx.globalAlpha = 1;
      }
      ctx.setLineDash([]);
      // The planned band: its poses, t x y theta per point.
      const b = c.band;
      if (b.length < 4) return;
      ctx.strokeStyle = C.band;
      ctx.fillStyle = C.band;
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let j = 0; j + 3 < b.length; j += 4) {
        const [cx, cy] = this.toCanvas(b[j + 1], b[j + 2]);
        if (j === 0) ctx.moveTo(cx, cy); else ctx.lineTo(cx, cy);
      }
      ctx.stroke();
      for (let j = 0; j + 3 < b.length; j += 4) {
        const [cx, cy] = this.toCanvas(b[j + 1], b[j + 2]);
        ctx.beginPath();
        ctx.arc(cx, cy, 2.2, 0, 2 * Math.PI);
        ctx.fill();
      }
    }

    drawPeople(ti) {
      if (ti < 0) return;
      const ctx = this.ctx;
      ctx.font = 'bold 11px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      for (const p of this.people) {
        const x = p.x[ti];
        const y = p.y[ti];
        if (x === null || y === null) continue;  // absent at t
        const radius = this.personRadius.get(p.id) ||
            (this.d.metrics && this.d.metrics.person_radius_m) || 0.3;
        const [cx, cy] = this.toCanvas(x, y);
        const colour = this.personColour.get(p.id);
        ctx.fillStyle = colour;
        ctx.globalAlpha = 0.85;
        ctx.beginPath();
        ctx.arc(cx, cy, Math.max(4, radius * this.scale), 0, 2 * Math.PI);
        ctx.fill();
        ctx.globalAlpha = 1;
        ctx.strokeStyle = '#222';
        ctx.lineWidth = 1;
        ctx.stroke();
        ctx.fillStyle = '#fff';
        ctx.fillText(String(p.id), cx, cy);
      }
    }

    drawRobot() {
      const ctx = this.ctx;
      const pose = this.robotPose();
      const [cx, cy] = this.toCanvas(pose.x, pose.y);
      const r = Math.max(5, this.robotRadius * this.scale);
      ctx.fillStyle = C.robot;
      ctx.beginPath();
      ctx.arc(cx, cy, r, 0, 2 * Math.PI);
      ctx.fill();
      // Heading: from the centre past the rim (screen y points down).
      ctx.strokeStyle = C.robotHeading;
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.lineTo(cx + 1.6 * r * Math.cos(pose.theta),
                 cy - 1.6 * r * Math.sin(pose.theta));
      ctx.stroke();
    }

    // The panel: clock, the cycle at or before t, its status, reason and
    // command.
    updatePanel() {
      const c = this.cycles;
      document.getElementById('clock').textContent =
          't = ' + this.t.toFixed(2) + ' s of ' + this.t1.toFixed(2) + ' s';
      const i = this.cycleIndex();
      const table = document.getElementById('cycle');
      const rows = [];
      if (i < 0) {
        rows.push(['cycle', 'none yet']);
      } else {
        const status = el('span', {class: 'status status-' + c.status[i],
                                   text: c.status[i]});
        rows.push(['cycle', (i + 1) + ' of ' + c.t.length + ' (t = ' +
                   c.t[i].toFixed(2) + ' s)']);
        rows.push(['status', status]);
        rows.push(['reason', c.reason[i] || '\u2013']);
        rows.push(['command', 'v ' + fmt(c.cmd_v[i], 3) + ' m/s, \u03c9 ' +
                   fmt(c.cmd_omega[i], 3) + ' rad/s']);
        rows.push(['robot', 'v ' + fmt(c.v[i], 3) + ' m/s, \u03c9 ' +
                   fmt(c.omega[i], 3) + ' rad/s']);
        rows.push(['people tracked', String(c.num_people[i])]);
        rows.push(['planning', fmt(c.planning_ms[i], 3) + ' ms (prediction ' +
                   fmt(c.prediction_ms[i], 3) + ' ms)']);
        if (this.d.bands) {
          const b = this.d.bands[i];
          const people = b.people.length;
          rows.push(['band', (b.band.length / 4) + ' poses' +
                     (b.band.length >= 4 ? ' over ' +
                          fmt(b.band[b.band.length - 4], 3) + ' s' : '') +
                     '; predictions of ' + people +
                     (people === 1 ? ' person' : ' people')]);
        }
      }
      table.replaceChildren(...rows.map(([k, v]) => el('tr', {}, [
        el('th', {text: k}),
        el('td', {}, [typeof v === 'string' ? document.createTextNode(v) : v]),
      ])));
      this.slider.value = this.t;
    }

    render() {
      this.draw();
      this.updatePanel();
    }

    setTime(t) {
      this.t = Math.min(this.t1, Math.max(this.t0, t));
      this.render();
    }

    step(direction) {
      this.pause();
      const t = this.cycles.t;
      if (direction > 0) {
        const next = t.find((x) => x > this.t + 1e-6);
        this.setTime(next === undefined ? this.t1 : next);
      } else {
        let prev = this.t0;
        for (const x of t) if (x < this.t - 1e-6) prev = x;
        this.setTime(prev);
      }
    }

    play() {
      if (this.t >= this.t1 - 1e-9) this.t = this.t0;
      this.playing = true;
      this.playButton.textContent = '\u275a\u275a Pause';
      let last = null;
      const frame = (now) => {
        if (!this.playing) return;
        if (last !== null) this.t += (now - last) / 1000 * this.speed;
        last = now;
        if (this.t >= this.t1) {
          this.t = this.t1;
          this.pause();
        }
        this.render();
        if (this.playing) requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    }

    pause() {
      this.playing = false;
      this.playButton.textContent = '\u25b6 Play';
    }

    toggle() { if (this.playing) this.pause(); else this.play(); }

    start() {
      const d = this.d;
      const m = d.metrics;
      const title = m ? m.scenario + ' / ' + m.planner + ' / seed ' + m.seed
                      : d.title;
      document.title = title + ' \u2013 mpteb episode';
      document.getElementById('title').textContent = title;
      const n = this.people.length;
      document.getElementById('subtitle').textContent =
          d.title + ': ' + this.cycles.t.length + ' control cycles, ' + n +
          (n === 1 ? ' person' : ' people');
      this.slider = document.getElementById('slider');
      this.slider.min = this.t0;
      this.slider.max = this.t1;
      this.playButton = document.getElementById('play');
      this.slider.addEventListener('input', () => {
        this.setTime(parseFloat(this.slider.value));
      });
      this.playButton.addEventListener('click', () => this.toggle());
      document.getElementById('prev').addEventListener('click',
          () => this.step(-1));
      document.getElementById('next').addEventListener('click',
          () => this.step(1));
      const speed = document.getElementById('speed');
      speed.addEventListener('change', () => {
        this.speed = parseFloat(speed.value);
      });
      document.addEventListener('keydown', (e) => {
        if (e.target && e.target.type === 'search') return;
        if (e.key === ' ' || e.code === 'Space') {
          e.preventDefault();
          if (!e.repeat) this.toggle();
        } else if (e.key === 'ArrowRight') {
          e.preventDefault();
          this.step(1);
        } else if (e.key === 'ArrowLeft') {
          e.preventDefault();
          this.step(-1);
        }
      });
      // A focused button would also take the space bar's click on key up.
      document.addEventListener('keyup', (e) => {
        if (e.key === ' ' || e.code === 'Space') e.preventDefault();
      });
      this.showNotes();
      this.showLegend();
      this.showOutcome();
      window.addEventListener('resize', () => { this.layout(); this.render(); });
      this.layout();
      this.render();
    }

    showNotes() {
      const notes = document.getElementById('notes');
      const add = (html) => notes.appendChild(el('p', {}, html));
      if (!this.d.bands) {
        add(['no bands.csv (run with --bands): the planned band and the ' +
             'predictions are not drawn']);
      }
      if (!this.world) {
        add(['no world.json (written by an older mpteb run): walls, ' +
             'obstacles and the goal are not drawn']);
      }
      if (!this.traj) {
        add(['no trajectory.csv: the robot is shown at each cycle, the ' +
             'people not at all']);
      }
    }

    showLegend() {
      const swatch = (paint) => {
        const c = el('canvas', {width: '30', height: '16'});
        const ctx = c.getContext('2d');
        paint(ctx);
        return c;
      };
      const line = (colour, width, dash) => (ctx) => {
        ctx.strokeStyle = colour; ctx.lineWidth = width;
        ctx.setLineDash(dash || []);
        ctx.beginPath(); ctx.moveTo(2, 8); ctx.lineTo(28, 8); ctx.stroke();
      };
      const disc = (colour, heading) => (ctx) => {
        ctx.fillStyle = colour;
        ctx.beginPath(); ctx.arc(12, 8, 6, 0, 2 * Math.PI); ctx.fill();
        if (heading) {
          ctx.strokeStyle = C.robotHeading; ctx.lineWidth = 2;
          ctx.beginPath(); ctx.moveTo(12, 8); ctx.lineTo(24, 8); ctx.stroke();
        }
      };
      const items = [
        [disc(C.robot, true), 'robot at t, heading; its path so far'],
        [line(C.band, 2), 'planned band of the cycle at or before t'],
      ];
      const ids = this.people.map((p) => p.id);
      if (ids.length > 0) {
        items.push([disc(PEOPLE[0]), 'people at t (the number: their id), ' +
                    'their paths so far']);
        items.push([line(PEOPLE[0], 1, [4, 3]),
                    'predicted futures of the tracks, every sample (dot: ' +
                    'the end), in the colour of the person tracked']);
      }
      if (this.d.bands) {
        items.push([line('#555', 1, [4, 3]),
                    'predictions of a track with no person within 1.5 m']);
      }
      items.push([(ctx) => { ctx.fillStyle = C.obstacle; ctx.strokeStyle = C.wall;
                             ctx.fillRect(4, 3, 22, 10); ctx.strokeRect(4, 3, 22, 10); },
                  'obstacles; walls as dark lines']);
      items.push([(ctx) => { ctx.strokeStyle = C.goal; ctx.lineWidth = 2;
                             ctx.beginPath(); ctx.arc(15, 8, 6, 0, 2 * Math.PI);
                             ctx.stroke(); },
                  'goal (circle: its tolerance); dashed blue: the start']);
      const list = document.getElementById('legend');
      for (const [paint, text] of items) {
        list.appendChild(el('li', {}, [swatch(paint), text]));
      }
      // The people's own colours.
      if (ids.length > 1) {
        const li = el('li', {}, ['colours:']);
        for (const p of this.people) {
          li.appendChild(el('span', {text: String(p.id), style:
              'color:#fff;padding:0 0.35em;border-radius:3px;background:' +
              this.personColour.get(p.id)}));
        }
        list.appendChild(li);
      }
    }

    showOutcome() {
      const m = this.d.metrics;
      const box = document.getElementById('outcome');
      if (m) {
        const outcome = m.success ? 'success' : m.collisions > 0 ?
            'collision' : m.timeout ? 'timeout' : 'stopped';
        box.appendChild(el('p', {text: 'Outcome: ' + outcome + ' after ' +
            fmt(m.total_time_s, 3) + ' s, path ' + fmt(m.path_length_m, 3) +
            ' m, min H-R distance ' + fmt(m.min_hr_center_m, 3) +
            ' m (centres), ' + fmt(m.collisions) + ' collisions.'}));
      }
      if (this.d.episode_png) {
        box.appendChild(el('p', {}, [el('a', {href: this.d.episode_png,
                                              text: 'episode.png'})]));
      }
      box.appendChild(el('p', {}, [el('a', {href: this.d.folder,
                                            text: 'the episode\'s files'})]));
    }
  }

  function fail(text) {
    const main = document.querySelector('main');
    main.replaceChildren(el('p', {class: 'error', text: text}));
  }

  if (document.body.classList.contains('player-page')) {
    if (!window.MPTEB_EPISODE) {
      fail('The episode\'s data script did not load (data/ missing?).');
    } else {
      const player = new Player(window.MPTEB_EPISODE);
      window.mptebPlayer = player;  // for the browser test and the console
      player.start();
    }
  } else if (!window.MPTEB_SUMMARY) {
    fail('data/summary.js did not load (data/ missing?).');
  } else {
    showSummary(window.MPTEB_SUMMARY, document.getElementById('summary'));
  }
})();
