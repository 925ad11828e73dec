// The one DOM helper the page's modules share: an element with its attributes ("text" sets its
// text) and its children.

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
