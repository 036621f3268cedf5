// Opens a Rerun web viewer page in Debian's chromium (software rendering: no GPU needed), waits
// for it to draw, and saves a screenshot. Run by scripts/viewer_screenshot.sh.
// usage: node viewer_screenshot.js URL OUT.png [WAIT_MS]
const { chromium } = require('playwright-core');

(async () => {
  const [url, out, wait] = [process.argv[2], process.argv[3], Number(process.argv[4] || 40000)];
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox'],
  });
  const page = await browser.newPage({ viewport: { width: 1600, height: 900 } });
  await page.goto(url);
  await page.waitForTimeout(wait);
  await page.screenshot({ path: out });
  await browser.close();
})();
