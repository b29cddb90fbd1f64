// Wind force on every quad face (eqs. 3.13-3.15 of the thesis), one texel per face of the
// (cols - 1) x (rows - 1) face target. Face (i, j) spans particles (i, j), (i+1, j),
// (i, j+1), (i+1, j+1) and is split into two triangles along its (i, j)-(i+1, j+1)
// diagonal. With the relative air velocity v = wind - face velocity (the mean of the four
// corners, which also damps the motion of the cloth through the air) each triangle of area
// vector A = 1/2 e1 x e2 (eq. 3.13) feels
//   F = 1/2 rho C |v|^2 (A . n_w) n = [1/2 rho C |v| (A . v) / |A|] A      (eq. 3.15)
// so F is along the normal, vanishes when the wind is parallel to the cloth, and is
// 1/2 rho C v^2 |A| when it is perpendicular. v is capped at the length uSpeedCap
// (shared/flag/wind.js aeroSpeedCap: beyond any wind and flag motion the parameters
// allow), which bounds the force and its derivatives, the damping and the stiffness the
// wind adds, by the values the stability bound uses (shared/flag/stability.js).
// Output xyz: the force of the face [N].
// Twin: facesKernel in shared/flag/cpu.js (same operations, same order).
precision highp float;

uniform sampler2D uPosition; // particles: xyz [m], w inverse mass [1/kg]
uniform sampler2D uVelocity; // particles: xyz [m/s]
uniform vec2 uGrid;          // particles: cols, rows
uniform vec3 uWind;          // wind at the time of this stage [m/s]
uniform float uAero;         // 1/2 rho C [kg/m^3]
uniform float uSpeedCap;     // largest relative air speed used [m/s]

vec3 particle(sampler2D field, vec2 cell) {
  return texture2D(field, (cell + 0.5) / uGrid).xyz;
}

// The factor on A of eq. 3.15; zero for a degenerate triangle.
float triangleScale(vec3 area, vec3 vRel, float speed) {
  float a = sqrt(dot(area, area));
  if (a == 0.0) return 0.0;
  return uAero * speed * dot(area, vRel) / a;
}

void main() {
  vec2 cell = floor(gl_FragCoord.xy);
  vec3 p00 = particle(uPosition, cell);
  vec3 p10 = particle(uPosition, cell + vec2(1.0, 0.0));
  vec3 p01 = particle(uPosition, cell + vec2(0.0, 1.0));
  vec3 p11 = particle(uPosition, cell + vec2(1.0, 1.0));
  vec3 v00 = particle(uVelocity, cell);
  vec3 v10 = particle(uVelocity, cell + vec2(1.0, 0.0));
  vec3 v01 = particle(uVelocity, cell + vec2(0.0, 1.0));
  vec3 v11 = particle(uVelocity, cell + vec2(1.0, 1.0));

  vec3 vRel = uWind - (((v00 + v10) + v01) + v11) * 0.25;
  float speed = sqrt(dot(vRel, vRel));
  if (speed > uSpeedCap) {
    vRel *= uSpeedCap / speed;
    speed = uSpeedCap;
  }
  vec3 e10 = p10 - p00;
  vec3 e11 = p11 - p00;
  vec3 e01 = p01 - p00;
  vec3 a1 = 0.5 * cross(e10, e11);
  vec3 a2 = 0.5 * cross(e11, e01);
  float s1 = triangleScale(a1, vRel, speed);
  float s2 = triangleScale(a2, vRel, speed);
  gl_FragColor = vec4(s1 * a1 + s2 * a2, 0.0);
}
