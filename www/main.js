// Starts the wasm module and hands it the page's canvas.
import init, { draw_spring_demo } from '../pkg/relativistic_springs.js';

await init();
draw_spring_demo(document.getElementById('demo'));
document.body.dataset.ready = '1';
