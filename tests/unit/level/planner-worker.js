/**
 * Runs the planner (planner.js) in a worker thread: plain Node, outside Jest's
 * module sandbox, which slows tight simulation loops down about threefold.
 */
import { readFileSync } from 'node:fs';
import { parentPort, workerData } from 'node:worker_threads';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { plan } from './planner.js';

const { file, maxStrokes } = workerData;
const level = loadLevel(readFileSync(file), { parseXml });
parentPort.postMessage(plan(level, maxStrokes));
