// Acceleration of every particle: the superposition of section 3.6 in one pass.
//   springs and dampers of the three groups (eqs. 3.2-3.10), twelve neighbours in the
//   order of NEIGHBOURS in shared/flag/grid.js. The constants are those of one inside
//   spring of each kind (grid.js springConstants: the sheet constant of the group times the
//   cell geometry); a spring along the border of the sheet, which has cloth on one side
//   only, takes half (grid.js boundaryFactor);
//   a quarter of the wind force of each adjacent face (cloth-faces.frag). Only faces that
//   exist are counted, so at an edge (two faces) or a corner (one) the shares of every
//   face still sum to its force; the linear-filter lookup would count clamped
//   faces twice or four times there;
//   a = w F + g - c_air v with w the inverse mass; zero for a pinned particle (w = 0).
// Output xyz: acceleration [m/s^2]. Twin: accelKernel in shared/flag/cpu.js.
precision highp float;

uniform sampler2D uPosition;  // xyz [m], w inverse mass [1/kg]
uniform sampler2D uVelocity;  // xyz [m/s]
uniform sampler2D uFaceForce; // (cols - 1) x (rows - 1): xyz [N]
uniform vec2 uGrid;           // cols, rows
uniform vec3 uRest;           // rest lengths: along a row, along a column, diagonal [m]
uniform vec2 uStructuralX;    // a spring along a row: stiffness kP [N/m], damping kT [N s/m]
uniform vec2 uStructuralY;    // along a column
uniform vec2 uShear;          // diagonal
uniform vec2 uBendX;          // two cells along a row
uniform vec2 uBendY;          // two cells along a column
uniform vec3 uGravity;        // [m/s^2]
uniform float uAirDamping;    // linear drag [1/s]

// Force on particle 1 from the spring and damper to the neighbour at cell + offset [N].
vec3 spring(vec3 x1, vec3 v1, vec2 cell, vec2 offset, float restLength, vec2 k) {
  vec2 other = cell + offset;
  if (other.x < 0.0 || other.y < 0.0 || other.x >= uGrid.x || other.y >= uGrid.y) {
    return vec3(0.0);
  }
  vec2 uv = (other + 0.5) / uGrid;
  vec3 d = texture2D(uPosition, uv).xyz - x1;
  float len = sqrt(dot(d, d));
  if (len == 0.0) return vec3(0.0);
  vec3 n = d / len;
  // Eqs. 3.4-3.5: kP dl with dl = x12 - n l0 = (|x12| - l0) n, written so that the small
  // difference |x12| - l0 is formed once; eqs. 3.8-3.9: kT ((v2 - v1) . n) n.
  float s = k.x * (len - restLength) + k.y * dot(texture2D(uVelocity, uv).xyz - v1, n);
  return s * n;
}

vec3 face(vec2 faceCell) {
  vec2 faces = uGrid - 1.0;
  if (faceCell.x < 0.0 || faceCell.y < 0.0 || faceCell.x >= faces.x || faceCell.y >= faces.y) {
    return vec3(0.0);
  }
  return texture2D(uFaceForce, (faceCell + 0.5) / faces).xyz;
}

void main() {
  vec2 cell = floor(gl_FragCoord.xy);
  vec2 uv = (cell + 0.5) / uGrid;
  vec4 p = texture2D(uPosition, uv);
  if (p.w == 0.0) {
    gl_FragColor = vec4(0.0);
    return;
  }
  vec3 x1 = p.xyz;
  vec3 v1 = texture2D(uVelocity, uv).xyz;

  // Row springs in the top and bottom rows, column springs in the first and last
  // columns, run along the border: half the constants (exact in float arithmetic).
  float rowEdge = (cell.y == 0.0 || cell.y == uGrid.y - 1.0) ? 0.5 : 1.0;
  float columnEdge = (cell.x == 0.0 || cell.x == uGrid.x - 1.0) ? 0.5 : 1.0;
  vec2 structuralX = rowEdge * uStructuralX;
  vec2 structuralY = columnEdge * uStructuralY;
  vec2 bendX = rowEdge * uBendX;
  vec2 bendY = columnEdge * uBendY;

  vec3 f = vec3(0.0);
  f += spring(x1, v1, cell, vec2(1.0, 0.0), uRest.x, structuralX);
  f += spring(x1, v1, cell, vec2(-1.0, 0.0), uRest.x, structuralX);
  f += spring(x1, v1, cell, vec2(0.0, 1.0), uRest.y, structuralY);
  f += spring(x1, v1, cell, vec2(0.0, -1.0), uRest.y, structuralY);
  f += spring(x1, v1, cell, vec2(1.0, 1.0), uRest.z, uShear);
  f += spring(x1, v1, cell, vec2(-1.0, -1.0), uRest.z, uShear);
  f += spring(x1, v1, cell, vec2(1.0, -1.0), uRest.z, uShear);
  f += spring(x1, v1, cell, vec2(-1.0, 1.0), uRest.z, uShear);
  f += spring(x1, v1, cell, vec2(2.0, 0.0), 2.0 * uRest.x, bendX);
  f += spring(x1, v1, cell, vec2(-2.0, 0.0), 2.0 * uRest.x, bendX);
  f += spring(x1, v1, cell, vec2(0.0, 2.0), 2.0 * uRest.y, bendY);
  f += spring(x1, v1, cell, vec2(0.0, -2.0), 2.0 * uRest.y, bendY);

  vec3 wind = vec3(0.0);
  wind += face(cell + vec2(-1.0, -1.0));
  wind += face(cell + vec2(0.0, -1.0));
  wind += face(cell + vec2(-1.0, 0.0));
  wind += face(cell);
  f += 0.25 * wind;

  gl_FragColor = vec4(p.w * f + uGravity - uAirDamping * v1, 0.0);
}
