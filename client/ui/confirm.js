/**
 * An inline confirmation: a `role="alertdialog"` region already in the page (hidden), with
 * a confirm and a cancel button. Opening it moves the focus to the cancel button, the safe
 * one (a key held down on the button that opened it repeats onto whatever has the focus),
 * Tab and Shift+Tab stay between its buttons, Escape cancels, and closing it gives the
 * focus back to where it was.
 */

/**
 * @param {object} parts
 * @param {HTMLElement} parts.dialog  the region (hidden until opened)
 * @param {HTMLButtonElement} parts.confirmButton
 * @param {HTMLButtonElement} parts.cancelButton
 * @param {() => void} parts.onConfirm
 */
export function createConfirm({ dialog, confirmButton, cancelButton, onConfirm }) {
  /** @type {HTMLElement | null} */
  let returnFocus = null;

  confirmButton.addEventListener('click', () => {
    close(false);
    onConfirm();
  });
  cancelButton.addEventListener('click', () => close());
  dialog.addEventListener('keydown', (event) => {
    if (event.key === 'Escape') {
      // Only the question is dismissed, not the panel it sits in.
      event.preventDefault();
      event.stopPropagation();
      close();
    } else if (event.key === 'Tab') {
      event.preventDefault();
      const next = document.activeElement === confirmButton ? cancelButton : confirmButton;
      next.focus();
    }
  });

  /** @param {boolean} [restoreFocus] */
  function close(restoreFocus = true) {
    if (dialog.hidden) return;
    dialog.hidden = true;
    const back = returnFocus;
    returnFocus = null;
    if (restoreFocus && back?.isConnected) back.focus();
  }

  return {
    get isOpen() {
      return !dialog.hidden;
    },
    open() {
      if (!dialog.hidden) return;
      returnFocus = /** @type {HTMLElement | null} */ (document.activeElement);
      dialog.hidden = false;
      cancelButton.focus();
    },
    /** Closes it without confirming (the screen it belongs to went away). */
    close,
  };
}
