// The DOM helpers the page's modules share: an element with its attributes ("text" sets its
// text) and its children; writes that happen only when the value changes (the controls are
// drawn from each snapshot, several times a second: an attribute written again with the same
// value still makes the browser recheck the element's style).

/** A new `tag` element with `attrs` (the key "text" sets its text content) and `children`. */
export function el(tag, attrs = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (key === "text") node.textContent = value;
    else node.setAttribute(key, value);
  }
  node.append(...children);
  return node;
}

/** Sets attribute `name` of `node` to `value` unless it already has it. */
export function setAttr(node, name, value) {
  if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}

/** Hides or shows `node` unless it already is. */
export function setHidden(node, hidden) {
  if (node.hidden !== hidden) node.hidden = hidden;
}

/** Sets property `key` of `node` (a control's value, say) to `value` unless it already is. */
export function setProp(node, key, value) {
  if (node[key] !== value) node[key] = value;
}
