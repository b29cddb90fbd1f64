/**
 * The level-store contract (tests/helpers/level-store-contract.js) for the stores that need
 * no server: the memory store and the file store. The Redis store runs the same suite
 * against a real redis-server in tests/integration/level-stores.integration.js.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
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
  teardown: async () => {},
});

levelStoreContract('the file store', {
  setup: async () => mkdtempSync(join(tmpdir(), 'flagstick-store-')),
  open: (dir, log) => openFileLevelStore(dir, { log }),
  damage: async (dir, id) => writeFileSync(join(dir, 'levels', `${id}.json`), '{ broken'),
  teardown: async (dir) => rmSync(dir, { recursive: true, force: true }),
});
