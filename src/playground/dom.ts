// The page's elements by id (index.html), typed by the caller.

/** The element of index.html with this id. */
export const $ = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;

/** Shows `message` in `box` (as text: nothing from the URL or an error becomes markup), or hides the box for null. */
export function say(box: HTMLElement, message: string | null): void {
  if (message !== null) box.textContent = message;
  box.hidden = message === null;
}

/** Lists `messages` in `box` as text, with a button that dismisses them; hides the box when there are none. */
export function showNotices(box: HTMLElement, messages: readonly string[]): void {
  box.replaceChildren();
  if (!messages.length) return say(box, null);
  const list = document.createElement('ul');
  for (const m of messages) list.append(Object.assign(document.createElement('li'), { textContent: m }));
  const close = Object.assign(document.createElement('button'), { type: 'button', textContent: 'dismiss' });
  close.addEventListener('click', () => say(box, null));
  box.append(list, close);
  box.hidden = false;
}
