// Placeholder home page: shows that the client loaded, that the import map resolves
// three and shared/, and that the server is healthy.
import { REVISION } from 'three';
import { GlComputeError } from '@shared/gpu/gl-compute.js';
const status = document.getElementById('status');

async function checkHealth() {
  try {
    const res = await fetch('/healthz');
    const body = await res.json();
    status.textContent = `Server ${body.status}, version ${body.version}`;
    status.dataset.three = REVISION;
    status.dataset.shared = GlComputeError.name;
  } catch (err) {
    status.textContent = `Server unreachable: ${err.message}`;
  }
}

checkHealth();
