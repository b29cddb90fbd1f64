/**
 * A "copy" button: puts a text on the clipboard and says so on the button for a moment. Where
 * the clipboard is refused (a page not served over HTTPS or localhost, a denied permission)
 * the text is selected in its field instead, for the person to copy themselves.
 */

/** How long the button says what happened, in ms. */
const FEEDBACK_MS = 1800;

/**
 * @param {HTMLButtonElement | HTMLElement} button
 * @param {() => string} text  what to copy, read at the click
 * @param {HTMLInputElement | null} [field]  the text shown, selected when copying fails
 */
export function attachCopy(button, text, field = null) {
  const label = button.textContent;
  let timer = 0;
  button.addEventListener('click', async () => {
    window.clearTimeout(timer);
    try {
      await navigator.clipboard.writeText(text());
      button.textContent = 'Copied!';
    } catch {
      if (field) {
        field.hidden = false;
        field.select();
      }
      button.textContent = 'Press Ctrl+C';
    }
    timer = window.setTimeout(() => (button.textContent = label), FEEDBACK_MS);
  });
}
