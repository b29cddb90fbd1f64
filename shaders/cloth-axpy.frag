// out = a + uScale * b on xyz, keeping the w of a: every explicit update of the integrators,
// x + h v (w: the inverse mass rides along) and v + h a (eqs. 3.17-3.20, the RK4 stages).
// Twin: axpyKernel in shared/flag/cpu.js.
precision highp float;

uniform sampler2D uA;
uniform sampler2D uB;
uniform float uScale; // the step factor [s]
uniform vec2 uGrid;   // cols, rows

void main() {
  vec2 uv = gl_FragCoord.xy / uGrid;
  vec4 a = texture2D(uA, uv);
  gl_FragColor = vec4(a.xyz + uScale * texture2D(uB, uv).xyz, a.w);
}
