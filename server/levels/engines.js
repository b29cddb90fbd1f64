/**
 * The real level loader and physics, as the catalog and rooms use them: shared/level with
 * the @xmldom/xmldom parser (Node side), shared/physics with its swept solver, and the hole
 * analysis (shared/analysis) that plays an upload before any person does.
 */
import { loadLevel, sanitizeSvg } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { createWorld, simulateShot } from '../../shared/physics/index.js';
import { analyzeHole } from '../../shared/analysis/index.js';

export const engines = Object.freeze({
  loadLevel,
  sanitizeSvg,
  parseXml,
  createWorld,
  simulateShot,
  analyzeHole,
});
