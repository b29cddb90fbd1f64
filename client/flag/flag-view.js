/**
 * The three.js scene that draws a flag: the cloth (shaders/flag.vert and flag.frag read
 * positions and normals straight from the state textures), a pole and the lights.
 * The cloth texture is a canvas (the banner's hole number and course name, the lab's
 * pattern). A new grid size needs a new view; everything else is a setter.
 */
import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Color,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  LinearFilter,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  RawShaderMaterial,
  Scene,
  SphereGeometry,
  Vector3,
} from 'three';
import { RENDER_SHADERS } from '@shared/flag/shaders.js';

/** Radius of the pole [m]. */
const POLE_RADIUS_M = 0.025;

/**
 * The cloth's mesh: one vertex per particle, two triangles per face, split along the
 * same diagonal as the wind's (cloth-faces.frag), so what is drawn is what is blown.
 * Each triangle runs counter-clockwise seen from +z, the side the normal points to at
 * rest, so that side is the front face (gl_FrontFacing) and the other the back (flag.frag).
 * @param {number} cols @param {number} rows
 */
function clothGeometry(cols, rows) {
  const cells = new Float32Array(cols * rows * 2);
  const uvs = new Float32Array(cols * rows * 2);
  for (let j = 0; j < rows; j += 1) {
    for (let i = 0; i < cols; i += 1) {
      const k = 2 * (j * cols + i);
      cells[k] = (i + 0.5) / cols;
      cells[k + 1] = (j + 0.5) / rows;
      uvs[k] = i / (cols - 1);
      uvs[k + 1] = 1 - j / (rows - 1); // row 0 is the top of the flag and of the canvas
    }
  }
  const index = new Uint32Array((cols - 1) * (rows - 1) * 6);
  let n = 0;
  for (let j = 0; j < rows - 1; j += 1) {
    for (let i = 0; i < cols - 1; i += 1) {
      const p00 = j * cols + i;
      const p10 = p00 + 1;
      const p01 = p00 + cols;
      const p11 = p01 + 1;
      index.set([p00, p11, p10, p00, p01, p11], n);
      n += 6;
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('aCell', new BufferAttribute(cells, 2));
  geometry.setAttribute('aUv', new BufferAttribute(uvs, 2));
  geometry.setIndex(new BufferAttribute(index, 1));
  return geometry;
}

export class FlagView {
  /**
   * @param {Record<string, string>} sources  shader file name -> text
   * @param {import('@shared/flag/params.js').FlagParams} params
   * @param {{ canvas: HTMLCanvasElement, background?: number | null, mirrored?: boolean, poleBelowM?: number,
   *   back?: 'readable' | 'through', fovDeg?: number }} options
   *   canvas: the cloth texture; background: scene colour, null for transparent;
   *   mirrored: pole on the right (the simulation still runs pole-left); back: 'readable'
   *   prints the back to read the right way round (a double-sided flag, the default),
   *   'through' shows the front's print from behind (flag.frag); fovDeg: the camera's
   *   vertical field of view
   */
  constructor(
    sources,
    params,
    {
      canvas,
      background = 0x1f5f3a,
      mirrored = false,
      poleBelowM = 0.6,
      back = 'readable',
      fovDeg = 30,
    },
  ) {
    this.params = params;
    this.scene = new Scene();
    this.scene.background = background === null ? null : new Color(background);
    this.camera = new PerspectiveCamera(fovDeg, 1, 0.05, 100);
    this.texture = new CanvasTexture(canvas);
    this.texture.minFilter = LinearFilter;
    this.texture.generateMipmaps = false;

    this.material = new RawShaderMaterial({
      name: 'flag',
      vertexShader: sources[RENDER_SHADERS.vertex],
      fragmentShader: sources[RENDER_SHADERS.fragment],
      side: DoubleSide,
      uniforms: {
        uPosition: { value: null },
        uNormal: { value: null },
        uBanner: { value: this.texture },
        uLightDirection: { value: new Vector3(0.35, 0.55, 0.76).normalize() },
        uAmbient: { value: 0.35 },
        uBackReadable: { value: back === 'readable' ? 1 : 0 },
      },
    });
    this.geometry = clothGeometry(params.cols, params.rows);
    this.cloth = new Mesh(this.geometry, this.material);
    this.cloth.frustumCulled = false; // positions come from a texture, not the geometry

    const poleHeight = params.heightM + poleBelowM + 0.08;
    this.poleGeometry = new CylinderGeometry(POLE_RADIUS_M, POLE_RADIUS_M, poleHeight, 20);
    this.poleMaterial = new MeshLambertMaterial({ color: 0xd9d4c7 });
    this.pole = new Mesh(this.poleGeometry, this.poleMaterial);
    this.pole.position.set(-POLE_RADIUS_M, params.heightM + 0.08 - poleHeight / 2, 0);
    this.knobGeometry = new SphereGeometry(POLE_RADIUS_M * 1.8, 16, 12);
    this.knobMaterial = new MeshLambertMaterial({ color: 0xe0b43c });
    this.knob = new Mesh(this.knobGeometry, this.knobMaterial);
    this.knob.position.set(-POLE_RADIUS_M, params.heightM + 0.08 + POLE_RADIUS_M, 0);

    this.scene.add(this.cloth, this.pole, this.knob);
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2);
    sun.position.set(2, 3, 4);
    this.scene.add(sun);
    if (mirrored) this.scene.scale.x = -1;
    this.frame();
  }

  /**
   * Points the camera at the flag from the front, fitting `spanM` metres across and at
   * least `heightSpanM` up and down (in the plane of the pole).
   * @param {{ aspect?: number, spanM?: number, heightSpanM?: number }} [options]
   */
  frame({
    aspect = this.camera.aspect,
    spanM = this.params.widthM * 1.5,
    heightSpanM = this.params.heightM * 1.6,
  } = {}) {
    const { widthM, heightM } = this.params;
    this.camera.aspect = aspect;
    const vertical = Math.max(spanM / aspect, heightSpanM);
    const distance = vertical / 2 / Math.tan((this.camera.fov * Math.PI) / 360);
    const side = this.scene.scale.x;
    this.camera.position.set((side * widthM) / 2, heightM * 0.45, distance);
    this.camera.lookAt((side * widthM) / 2, heightM * 0.45, 0);
    this.camera.updateProjectionMatrix();
  }

  /**
   * @param {import('three').Texture} position  xyz per particle
   * @param {import('three').Texture} normal
   */
  setState(position, normal) {
    this.material.uniforms.uPosition.value = position;
    this.material.uniforms.uNormal.value = normal;
  }

  /** Call after redrawing the cloth's canvas. */
  refreshTexture() {
    this.texture.needsUpdate = true;
  }

  /** @param {import('three').WebGLRenderer} renderer */
  render(renderer) {
    renderer.setRenderTarget(null);
    renderer.render(this.scene, this.camera);
  }

  dispose() {
    this.texture.dispose();
    this.material.dispose();
    this.geometry.dispose();
    this.poleGeometry.dispose();
    this.poleMaterial.dispose();
    this.knobGeometry.dispose();
    this.knobMaterial.dispose();
  }
}
