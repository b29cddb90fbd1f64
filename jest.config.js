/**
 * Jest runs two of the three harnesses (the browser one is Playwright's):
 *   unit         pure modules and in-process servers            npm run test:unit
 *   integration  real sockets against the real server (*.integration.js)
 *   gpu          shaders on headless-gl, under xvfb-run -a        npm run test:gpu
 * Native ESM: run through `node --experimental-vm-modules`, no transform.
 */
const common = { testEnvironment: 'node', transform: {} };

export default {
  projects: [
    { ...common, displayName: 'unit', testMatch: ['<rootDir>/tests/unit/**/*.test.js'] },
    {
      ...common,
      displayName: 'integration',
      testMatch: ['<rootDir>/tests/integration/**/*.integration.js'],
    },
    { ...common, displayName: 'gpu', testMatch: ['<rootDir>/tests/gpu/**/*.test.js'] },
  ],
};
