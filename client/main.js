// Entry point of the page: starts the client and shows the server's health on the home
// screen. three.js is not loaded here: only the flag banner needs it, in the game.
import { PROTOCOL_VERSION } from '@shared/protocol.js';
import { startApp } from './app.js';

startApp();

const status = document.getElementById('status');
if (status) {
  status.dataset.protocol = String(PROTOCOL_VERSION);
  fetch('/healthz')
    .then((res) => res.json())
    .then((body) => (status.textContent = `Server ${body.status}, version ${body.version}`))
    .catch((err) => (status.textContent = `Server unreachable: ${err.message}`));
}
