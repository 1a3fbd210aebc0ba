// The build canvas's camera as the page shows it (build-canvas.ts writes it on the canvas's data
// attributes at each render): world metres → page pixels, for the Build-mode browser tests. A blank
// page's view is 2000 px/m, x = 0.19 m at the centre, the ground 78 % down; a resize keeps the scale.
import type { Page } from 'playwright-core';

export type Vec2 = [number, number];

export async function buildCamera(page: Page): Promise<{ scale: number; centreX: number; groundY: number; width: number; height: number }> {
  return page.getByTestId('build-canvas').evaluate((el) => {
    const c = el as HTMLCanvasElement;
    return { scale: Number(c.dataset.scale), centreX: Number(c.dataset.centreX), groundY: Number(c.dataset.groundY), width: c.width, height: c.height };
  });
}

/** Where world point [x, y] (m) is on the page, by the build canvas's camera now. */
export async function toPage(page: Page, [x, y]: Vec2): Promise<Vec2> {
  const box = (await page.getByTestId('build-canvas').boundingBox())!;
  const cam = await buildCamera(page);
  const kx = box.width / cam.width, ky = box.height / cam.height;
  return [box.x + (cam.width / 2 + (x - cam.centreX) * cam.scale) * kx, box.y + (cam.groundY - y * cam.scale) * ky];
}
