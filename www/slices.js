// Work done between frames (issue 12.5), each piece in a task of its own, a MessageChannel
// message (it runs once the frame being drawn is painted, with none of setTimeout's clamping):
// after each animation frame that leaves a widget computing, one slice of its figure; and, with
// several inline widgets on a page, the frames of all but the first. A frame's drawing and a
// slice of computing, or two widgets' frames, are then never one task: the reader's clicks and
// keys are handled between them. No Worker is needed, so this runs the same in the single file,
// in an inline widget placed from another origin and under the site's Content Security Policy.
const channel = new MessageChannel();
const queue = []; // the tasks asked for, in order
const slicing = new Set(); // the widgets whose next slice is asked for

channel.port1.onmessage = () => queue.shift()?.();

/** Runs `task` soon, in a task of its own (after the frame being drawn, if asked in one). */
export function apart(task) {
  queue.push(task);
  channel.port2.postMessage(null);
}

/**
 * Asks for one slice of `widget`'s figure after this frame, if it is computing one (once
 * however often asked before it runs); `failed` gets the error the slice throws, if any.
 */
export function sliceAfterFrame(widget, failed) {
  if (!widget.computing() || slicing.has(widget)) return;
  slicing.add(widget);
  apart(() => {
    slicing.delete(widget);
    try {
      widget.compute_slice();
    } catch (error) {
      failed(error);
    }
  });
}
