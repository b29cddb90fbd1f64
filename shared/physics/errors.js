/**
 * The one error shared/physics throws: a world definition, shot or option that cannot be
 * simulated. `field` names the offending input the way the caller wrote it
 * (`radius`, `segments[3][2]`, `zones[0].polygon[5][1]`, `shot.vx`, `options.dtS`), so a
 * boundary (the CLI, the level loader, the server) can point at it.
 */
export class PhysicsDefinitionError extends Error {
  /**
   * @param {string} field  the offending input, e.g. "segments[3][2]"
   * @param {string} message  what is wrong with it, e.g. "must be a finite number"
   */
  constructor(field, message) {
    super(`${field}: ${message}`);
    this.name = 'PhysicsDefinitionError';
    /** Stable code for callers that switch on it. */
    this.code = 'PHYSICS_BAD_DEFINITION';
    this.field = field;
    this.detail = message;
  }
}
