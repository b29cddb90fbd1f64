/**
 * Wall geometry, precomputed once per world: the segment table (the seed's line
 * coefficients), the shared vertices, and which vertex circles can ever be touched.
 *
 * A vertex is an endpoint, shared by every segment that has exactly the same endpoint
 * coordinates (chained polylines from the level loader do). Seen from the ball's centre, a
 * wall is the set of points within r of its segments: a capsule made of two faces and two
 * vertex circles. At a vertex shared by several segments, the vertex circle is part of the
 * outline only where its outward normal n points away from every incident segment
 * (n . t_j <= 0 for each unit direction t_j from the vertex into segment j); elsewhere it is
 * inside a neighbour's capsule, whose face is reached first. At a straight (collinear) join
 * that valid arc has zero width, so the circle is dropped entirely: that is what keeps a
 * ball rolling along chained collinear pieces from feeling the joins.
 */

/**
 * Segment table: SEG_STRIDE doubles per kept segment i, at offset i * SEG_STRIDE:
 *   0 x1   1 y1   2 x2   3 y2     endpoints, scene units
 *   4 a    5 b                    seed eq. 4.2-4.4: (y2 - y1, x1 - x2) / length, a unit normal
 *   6 c                            c = -a x1 - b y1 (eq. 4.5, with the seed's typo corrected),
 *                                  so a x + b y + c is the signed distance to the line (eq. 4.6)
 *   7 tx   8 ty                   unit direction (x2 - x1, y2 - y1) / length = (-b, a)
 *   9 len                          length, scene units
 */
export const SEG_STRIDE = 10;

/**
 * @typedef {{
 *   segCount: number, seg: Float64Array, segVert: Int32Array,
 *   vertCount: number, vertXY: Float64Array, vertDirStart: Int32Array, vertDir: Float64Array,
 *   vertSeg: Int32Array, vertCap: Uint8Array }} WallGeometry
 *   segVert:   2 vertex indices per segment (start, end)
 *   vertXY:    x y per vertex
 *   vertDir:   unit directions t_j from a vertex into each incident segment, 2 doubles each;
 *              those of vertex v are entries vertDirStart[v] .. vertDirStart[v + 1] - 1
 *   vertSeg:   the incident segment of each of those entries
 *   vertCap:   1 when the vertex circle can be touched, 0 when it is dropped (straight join)
 */

/**
 * @param {Float64Array} segments  x1 y1 x2 y2 per segment, already checked and deduplicated
 * @param {number} coneTol  cosine tolerance (tolerance.js): joins straighter than this are
 *   straight
 * @returns {WallGeometry}
 */
export function buildWallGeometry(segments, coneTol) {
  const segCount = segments.length / 4;
  const seg = new Float64Array(segCount * SEG_STRIDE);
  const segVert = new Int32Array(segCount * 2);
  /** @type {Map<string, number>} */
  const vertexOf = new Map();
  /** @type {number[]} */
  const xy = [];
  /** @type {number[][]} */
  const incident = [];
  /** @type {number[][]} */
  const incidentSeg = [];

  /**
   * @param {number} x
   * @param {number} y
   * @param {number} tx
   * @param {number} ty
   * @param {number} i  the segment
   */
  const vertex = (x, y, tx, ty, i) => {
    const key = `${x},${y}`;
    let v = vertexOf.get(key);
    if (v === undefined) {
      v = xy.length / 2;
      vertexOf.set(key, v);
      xy.push(x, y);
      incident.push([]);
      incidentSeg.push([]);
    }
    incident[v].push(tx, ty);
    incidentSeg[v].push(i);
    return v;
  };

  for (let i = 0; i < segCount; i++) {
    const x1 = segments[i * 4];
    const y1 = segments[i * 4 + 1];
    const x2 = segments[i * 4 + 2];
    const y2 = segments[i * 4 + 3];
    // Eq. 4.2-4.5 of the thesis.
    const at = y2 - y1;
    const bt = x1 - x2;
    const len = Math.sqrt(at * at + bt * bt);
    const a = at / len;
    const b = bt / len;
    const o = i * SEG_STRIDE;
    seg[o] = x1;
    seg[o + 1] = y1;
    seg[o + 2] = x2;
    seg[o + 3] = y2;
    seg[o + 4] = a;
    seg[o + 5] = b;
    seg[o + 6] = -a * x1 - b * y1;
    seg[o + 7] = -b;
    seg[o + 8] = a;
    seg[o + 9] = len;
    segVert[i * 2] = vertex(x1, y1, -b, a, i);
    segVert[i * 2 + 1] = vertex(x2, y2, b, -a, i);
  }

  const vertCount = xy.length / 2;
  const vertDirStart = new Int32Array(vertCount + 1);
  for (let v = 0; v < vertCount; v++)
    vertDirStart[v + 1] = vertDirStart[v] + incident[v].length / 2;
  const vertDir = new Float64Array(vertDirStart[vertCount] * 2);
  const vertSeg = new Int32Array(vertDirStart[vertCount]);
  const vertCap = new Uint8Array(vertCount);
  for (let v = 0; v < vertCount; v++) {
    const dirs = incident[v];
    vertDir.set(dirs, vertDirStart[v] * 2);
    vertSeg.set(incidentSeg[v], vertDirStart[v]);
    vertCap[v] = straightJoin(dirs, coneTol) ? 0 : 1;
  }

  return {
    segCount,
    seg,
    segVert,
    vertCount,
    vertXY: Float64Array.from(xy),
    vertDirStart,
    vertDir,
    vertSeg,
    vertCap,
  };
}

/**
 * True when two incident directions are opposite within coneTol: then the valid arc of the
 * vertex circle (normals with n . t <= 0 for both) is narrower than coneTol, i.e. no contact
 * normal there could be told apart from the faces' own.
 * @param {number[]} dirs  tx ty per incident segment
 * @param {number} coneTol
 */
function straightJoin(dirs, coneTol) {
  for (let j = 0; j < dirs.length; j += 2) {
    for (let k = j + 2; k < dirs.length; k += 2) {
      const dot = dirs[j] * dirs[k] + dirs[j + 1] * dirs[k + 1];
      const cross = dirs[j] * dirs[k + 1] - dirs[j + 1] * dirs[k];
      if (dot < 0 && Math.abs(cross) <= coneTol) return true;
    }
  }
  return false;
}

/**
 * Largest absolute coordinate in a flat coordinate array (0 for an empty one).
 * @param {ArrayLike<number>} coords
 */
export function maxAbs(coords) {
  let m = 0;
  for (let i = 0; i < coords.length; i++) m = Math.max(m, Math.abs(coords[i]));
  return m;
}
