/**
 * The level-store contract (tests/helpers/level-store-contract.js) for the stores that need
 * no server: the memory store and the file store. The Redis store runs the same suite
 * against a real redis-server in tests/integration/level-stores.integration.js.
 */
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openFileLevelStore } from '../../../server/store/file-level-store.js';
import { createMemoryLevelStore } from '../../../server/store/level-store.js';
import { levelStoreContract } from '../../helpers/level-store-contract.js';

levelStoreContract('the memory store', {
  setup: async () => createMemoryLevelStore(),
  // One store is its own backing: "reopening" it is the same map.
  open: async (store) => store,
  damage: null,
  writeOldLayout: null,
  teardown: async () => {},
});

levelStoreContract('the file store', {
  setup: async () => mkdtempSync(join(tmpdir(), 'flagstick-store-')),
  open: (dir, log) => openFileLevelStore(dir, { log }),
  damage: async (dir, id) => writeFileSync(join(dir, 'levels', `${id}.json`), '{ broken'),
  // What the store wrote before levels had versions: <id>.json (the metadata) and <id>.svg.
  writeOldLayout: async (dir, meta, svg) => {
    mkdirSync(join(dir, 'levels'), { recursive: true });
    writeFileSync(join(dir, 'levels', `${meta.id}.svg`), svg);
    writeFileSync(join(dir, 'levels', `${meta.id}.json`), JSON.stringify(meta, null, 2));
  },
  teardown: async (dir) => rmSync(dir, { recursive: true, force: true }),
});
