/**
 * Every hostile input of the level issues (hostile-cases.js: the XML attacks, hostile numbers
 * and paths, scripts and external references, hostile CSS, text echoed in messages, the
 * nesting and size bombs of the shared fixtures) gets exactly its answer: the loader's error
 * code (or the warning of what it strips), and the sanitizer's refusal with its code or its
 * artwork with the dangerous part gone. Neither hangs: Jest's timeout fails a hang. Timings
 * are not asserted here (the machine is shared): `npm run bench:levels` measures them.
 * hostile-mutation.test.js runs the same cases against broken sanitizers, which must fail.
 */
import { sanitizeSvg } from '../../../shared/level/index.js';
import { CASES, checkCase } from './hostile-cases.js';

test.each(CASES.map((c) => [c.name, c]))('%s', (_name, c) => {
  checkCase(c, { sanitizeSvg });
});
