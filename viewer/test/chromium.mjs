// Launches Debian's chromium headless through playwright-core (never a downloaded browser).
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

export const CHROMIUM = process.env.PLACECOVER_CHROMIUM || '/usr/bin/chromium';

/** Flags of the dependency notes: software WebGL, no sandbox as root, no background traffic. */
export const CHROMIUM_ARGS = [
  '--headless=new', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader',
  '--disable-dev-shm-usage', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--disable-quic', '--no-first-run', '--disable-default-apps',
  '--disable-features=Translate,OptimizationHints,MediaRouter',
];

/** {browser, close()} with a new empty user-data dir that close() removes. */
export async function launch() {
  const userDir = mkdtempSync(path.join(tmpdir(), 'placecover-chromium-'));
  const context = await chromium.launchPersistentContext(userDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
  });
  return {
    context,
    async close() {
      await context.close();
      rmSync(userDir, { recursive: true, force: true });
    },
  };
}
