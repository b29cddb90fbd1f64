// Placeholder home page: shows that the client loaded and the server is healthy.
const status = document.getElementById('status');

async function checkHealth() {
  try {
    const res = await fetch('/healthz');
    const body = await res.json();
    status.textContent = `Server ${body.status}, version ${body.version}`;
  } catch (err) {
    status.textContent = `Server unreachable: ${err.message}`;
  }
}

checkHealth();
