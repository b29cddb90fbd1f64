// Two-sided diffuse lighting (section 3.9): the brightness is |n . l|, so the cloth is lit
// from both sides by one parallel light, as in the seed; the interpolated normal is
// renormalised per pixel. The banner texture gives the colour.
//
// The back: the mesh is wound so that its front faces (gl_FrontFacing) are the side the
// normal points to at rest (+z, toward the default camera), where the texture reads as
// drawn. Seen from behind, the cloth u runs the other way across the screen, so the
// print would read mirrored, as on a single-ply flag whose dye soaks through. With
// uBackReadable = 1 the back samples u mirrored (1 - u): a double-sided printed flag,
// whose text reads the right way round from both sides (the game banner). With 0 the
// back shows the print of the front from behind (the lab, where the pattern runs on across a
// fold).
precision highp float;

uniform sampler2D uBanner;
uniform vec3 uLightDirection; // view space, unit, pointing at the light
uniform float uAmbient;       // share of light that reaches every side, 0 to 1
uniform float uBackReadable;  // 1: the back is printed to read right; 0: shows through

varying vec3 vNormal;
varying vec2 vUv;

void main() {
  float diffuse = abs(dot(normalize(vNormal), uLightDirection));
  vec2 uv = vUv;
  if (!gl_FrontFacing && uBackReadable > 0.5) uv.x = 1.0 - uv.x;
  vec3 base = texture2D(uBanner, uv).rgb;
  gl_FragColor = vec4(base * (uAmbient + (1.0 - uAmbient) * diffuse), 1.0);
}
