// The RK4 combination (eq. 3.21): y + h/6 (k1 + 2 k2 + 2 k3 + k4), summed left to right,
// keeping the w of y. Run once for positions (k = the stage velocities) and once for
// velocities (k = the stage accelerations). Twin: rk4Kernel in shared/flag/cpu.js.
precision highp float;

uniform sampler2D uY;
uniform sampler2D uK1;
uniform sampler2D uK2;
uniform sampler2D uK3;
uniform sampler2D uK4;
uniform float uH6;  // h / 6 [s]
uniform vec2 uGrid; // cols, rows

void main() {
  vec2 uv = gl_FragCoord.xy / uGrid;
  vec4 y = texture2D(uY, uv);
  vec3 sum = texture2D(uK1, uv).xyz + 2.0 * texture2D(uK2, uv).xyz +
    2.0 * texture2D(uK3, uv).xyz + texture2D(uK4, uv).xyz;
  gl_FragColor = vec4(y.xyz + uH6 * sum, y.w);
}
