// Figures are computed between frames (issue 12.5): after each animation frame that leaves a
// widget computing, one slice of its figure runs in a task of its own, a MessageChannel
// message (it runs once the frame is painted, with none of setTimeout's clamping). A frame's
// drawing and a slice of computing are then never one task: the reader's clicks and keys are
// handled between them. No Worker is needed, so this runs the same in the single file, in an
// inline widget placed from another origin and under the site's Content Security Policy.
const channel = new MessageChannel();
const waiting = []; // [widget, failed], in the order asked

channel.port1.onmessage = () => {
  const [widget, failed] = waiting.shift() ?? [];
  try {
    widget?.compute_slice();
  } catch (error) {
    failed(error);
  }
};

/**
 * Asks for one slice of `widget`'s figure after this frame, if it is computing one (once
 * however often asked before it runs); `failed` gets the error the slice throws, if any.
 */
export function sliceAfterFrame(widget, failed) {
  if (!widget.computing() || waiting.some(([w]) => w === widget)) return;
  waiting.push([widget, failed]);
  channel.port2.postMessage(null);
}
