// Copies one RGBA float texture into the target, texel for texel.
precision highp float;

uniform sampler2D uSource;
uniform vec2 uResolution; // target size in texels

void main() {
  gl_FragColor = texture2D(uSource, gl_FragCoord.xy / uResolution);
}
