// Full-screen pass: two triangles covering clip space. Every compute pass uses it;
// fragment shaders address texels through gl_FragCoord, so no varying is needed.
precision highp float;

attribute vec2 aPosition;

void main() {
  gl_Position = vec4(aPosition, 0.0, 1.0);
}
