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
