// Two-sided diffuse lighting (section 3.9): the brightness is |n . l|, so the cloth is lit
// from both sides by one parallel light, as in the seed; the interpolated normal is
// renormalised per pixel. The banner texture gives the colour (the back shows it mirrored,
// as a real flag does).
precision highp float;

uniform sampler2D uBanner;
uniform vec3 uLightDirection; // view space, unit, pointing at the light
uniform float uAmbient;       // share of light that reaches every side, 0 to 1

varying vec3 vNormal;
varying vec2 vUv;

void main() {
  float diffuse = abs(dot(normalize(vNormal), uLightDirection));
  vec3 base = texture2D(uBanner, vUv).rgb;
  gl_FragColor = vec4(base * (uAmbient + (1.0 - uAmbient) * diffuse), 1.0);
}
