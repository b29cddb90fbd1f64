// Draws the cloth: each vertex is one particle, placed where the state texture says, with
// the normal from cloth-normals.frag. The three.js backend supplies the matrices.
precision highp float;

attribute vec2 aCell; // texel centre of the particle in the state textures, in [0, 1]^2
attribute vec2 aUv;   // banner texture coordinate

uniform sampler2D uPosition; // xyz [m]
uniform sampler2D uNormal;   // xyz, unit
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

varying vec3 vNormal; // view space
varying vec2 vUv;

void main() {
  vec3 position = texture2D(uPosition, aCell).xyz;
  vNormal = normalMatrix * texture2D(uNormal, aCell).xyz;
  vUv = aUv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
