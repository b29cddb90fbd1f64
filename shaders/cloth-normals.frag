// Unit normals by central differences (eqs. 3.22-3.25), one-sided at the edges, where the
// neighbour index is clamped to the grid:
//   n = (x(i+1, j) - x(i-1, j)) x (x(i, j-1) - x(i, j+1)),  normalised.
// Rows run down the flag, so the second tangent points up and the normal of a flat flag is +z.
// The 2h denominators of eq. 3.23 only scale n, so they are dropped, as in the seed.
// Twin: normalsKernel in shared/flag/cpu.js.
precision highp float;

uniform sampler2D uPosition; // xyz [m]
uniform vec2 uGrid;          // cols, rows

vec3 at(vec2 cell) {
  return texture2D(uPosition, (cell + 0.5) / uGrid).xyz;
}

void main() {
  vec2 cell = floor(gl_FragCoord.xy);
  vec2 last = uGrid - 1.0;
  vec3 along = at(vec2(min(cell.x + 1.0, last.x), cell.y)) - at(vec2(max(cell.x - 1.0, 0.0), cell.y));
  vec3 up = at(vec2(cell.x, max(cell.y - 1.0, 0.0))) - at(vec2(cell.x, min(cell.y + 1.0, last.y)));
  vec3 n = cross(along, up);
  float len = sqrt(dot(n, n));
  gl_FragColor = len > 0.0 ? vec4(n / len, 0.0) : vec4(0.0, 0.0, 1.0, 0.0);
}
