/**
 * The banner at the top of the game screen: the Flag engineer's GPU cloth
 * (client/flag/banner.js, which falls back to a static banner itself without WebGL 2 or
 * float targets). It is loaded on demand, and if even that module cannot load, a plain
 * text banner keeps the hole number and course name on screen, so the game never
 * depends on the flag.
 */
import { h, clear } from '../ui/dom.js';

/**
 * @typedef {{ holeNumber: number, courseName: string, wind?: unknown }} BannerInfo
 */

/**
 * @param {HTMLElement} container
 * @returns {{ show(info: BannerInfo): Promise<void>, dispose(): void }}
 */
export function createFlagSlot(container) {
  /** @type {{ update(info: BannerInfo): void, dispose(): void } | null} */
  let banner = null;
  let failed = false;
  /** @type {Promise<void> | null} */
  let mounting = null;
  /** @type {BannerInfo | null} */
  let latest = null;

  function fallback(info) {
    clear(container).append(
      h(
        'div',
        { class: 'static-banner banner-text', 'data-testid': 'flag-fallback' },
        `Hole ${info.holeNumber} · ${info.courseName}`,
      ),
    );
  }

  return {
    async show(info) {
      latest = info;
      container.setAttribute('aria-label', `Hole ${info.holeNumber}, ${info.courseName}`);
      container.setAttribute('role', 'img');
      if (failed) return fallback(info);
      if (banner) return banner.update(info);
      if (!mounting) {
        mounting = (async () => {
          try {
            const { mountFlagBanner } = await import('../flag/banner.js');
            clear(container);
            banner = mountFlagBanner(container, /** @type {BannerInfo} */ (latest));
          } catch (err) {
            failed = true;
            console.warn('Flag banner unavailable, showing a static one:', err);
            fallback(/** @type {BannerInfo} */ (latest));
          }
        })();
      }
      await mounting;
      if (banner && latest !== info) banner.update(/** @type {BannerInfo} */ (latest));
      else if (banner) banner.update(info);
    },
    dispose() {
      banner?.dispose();
      banner = null;
      mounting = null;
      clear(container);
    },
  };
}
