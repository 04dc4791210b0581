// Time interpolation along a placement's trajectory (pure; tested by node --test).

/**
 * Segment of a non-decreasing time array containing time t: {i, f} with the value at t equal
 * to lerp(v[i], v[i + 1], f). t is clamped to [times[0], times[last]]; zero-length segments are
 * skipped so f is always finite.
 */
export function segmentAt(times, t) {
  const n = times.length;
  if (n === 0) return { i: 0, f: 0 };
  if (n === 1 || t <= times[0]) return { i: 0, f: 0 };
  if (t >= times[n - 1]) return { i: n - 1, f: 0 };
  let lo = 0;
  let hi = n - 1;  // times[lo] <= t < times[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return { i: lo, f: span > 0 ? (t - times[lo]) / span : 0 };
}

/** Joint row at time t (linear interpolation between waypoints). */
export function interpolateRow(rows, times, t, out = []) {
  const { i, f } = segmentAt(times, t);
  const a = rows[i];
  const b = rows[Math.min(i + 1, rows.length - 1)];
  out.length = a.length;
  for (let k = 0; k < a.length; ++k) out[k] = a[k] + f * (b[k] - a[k]);
  return out;
}

/**
 * Point of a flat xyz polyline at time t, and how many whole vertices lie at or before t
 * (the travelled part of the path is vertices [0, count) plus the point).
 */
export function interpolatePath(path, times, t) {
  const { i, f } = segmentAt(times, t);
  const j = Math.min(i + 1, times.length - 1);
  const p = [0, 1, 2].map((k) => path[3 * i + k] + f * (path[3 * j + k] - path[3 * i + k]));
  return { point: p, count: i + 1 };
}

/** Playback state of one placement: time in trajectory seconds, speed factor, play/pause. */
export class Playback {
  constructor(duration = 0) {
    this.duration = duration;
    this.time = 0;
    this.playing = false;
    this.speed = 1;
    this.factor = 1;
    this.targetSeconds = 12;
    this.loop = true;
  }

  /** Sets the trajectory and a speed that plays it in about targetSeconds of wall time. */
  reset(duration) {
    this.duration = Math.max(0, duration);
    this.time = 0;
    this.speed = autoSpeed(this.duration, this.targetSeconds) * this.factor;
  }

  /** Multiplies the automatic speed by factor (the panel's 0.25x .. 4x). */
  setFactor(factor) {
    this.factor = factor > 0 ? factor : 1;
    this.speed = autoSpeed(this.duration, this.targetSeconds) * this.factor;
  }

  seek(t) {
    this.time = Math.min(Math.max(0, t), this.duration);
    return this.time;
  }

  /** Advances by dt seconds of wall time; returns true when the time changed. */
  advance(dt) {
    if (!this.playing || this.duration <= 0) return false;
    let t = this.time + dt * this.speed;
    if (t >= this.duration) {
      if (this.loop) t %= this.duration;
      else {
        t = this.duration;
        this.playing = false;
      }
    }
    this.time = t;
    return true;
  }
}

/** Speed factor (trajectory s per wall s) that plays duration in about targetSeconds. */
export function autoSpeed(duration, targetSeconds = 12) {
  if (!(duration > 0)) return 1;
  return Math.max(1, duration / targetSeconds);
}

/**
 * The whole mission as one timeline (docs/report.md): in driving order, each base leg before the
 * partial solution it drives to, then that placement's setup time, then its arm trajectory; the
 * legs that end elsewhere (the return to the start) last. A leg without a path takes no time.
 * Returns {segments: [{kind: 'leg' | 'setup' | 'arm', t0, duration, leg, placement}], duration}.
 */
export function missionTimeline(mission, placements) {
  const segments = [];
  let t = 0;
  const push = (kind, duration, leg, placement) => {
    segments.push({ kind, t0: t, duration, leg, placement });
    t += duration;
  };
  const legs = mission.legs;
  let li = 0;
  const pushLeg = (l) => {
    const last = l.times.length ? l.times[l.times.length - 1] : 0;
    if (l.path.length >= 3) push('leg', last, l.index, l.to);
  };
  for (const k of mission.order) {
    while (li < legs.length && legs[li].to === k) pushLeg(legs[li++]);
    if (mission.setupPerPlacement > 0) push('setup', mission.setupPerPlacement, -1, k);
    push('arm', placements[k].duration, -1, k);
  }
  while (li < legs.length) pushLeg(legs[li++]);
  return { segments, duration: t };
}

/** The segment of a mission timeline at time t (clamped), and the time into it. */
export function missionSegmentAt(timeline, t) {
  const segs = timeline.segments;
  if (!segs.length) return { segment: null, local: 0 };
  let lo = 0, hi = segs.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (segs[mid].t0 <= t) lo = mid;
    else hi = mid - 1;
  }
  const s = segs[lo];
  return { segment: s, local: Math.min(Math.max(0, t - s.t0), s.duration) };
}

/** Base pose [x, y, yaw] of a leg at time t into it (linear, yaw the short way). */
export function legPoseAt(leg, t) {
  const { i, f } = segmentAt(leg.times, t);
  const n = leg.path.length / 3;
  const j = Math.min(i + 1, n - 1);
  const p = leg.path;
  const dyaw = Math.atan2(Math.sin(p[3 * j + 2] - p[3 * i + 2]), Math.cos(p[3 * j + 2] - p[3 * i + 2]));
  return [p[3 * i] + f * (p[3 * j] - p[3 * i]), p[3 * i + 1] + f * (p[3 * j + 1] - p[3 * i + 1]), p[3 * i + 2] + f * dyaw];
}
