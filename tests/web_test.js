// web_test.js BUILD OUT TIMES FROM — plays the web pages in headless Chromium
// (Debian's chromium-headless-shell, software WebGL2) and reports what it
// saw, one fact a line, for tests/web_test.c to judge:
//   still T FILE          the dev page's frame at film time T (?t=T&size=640x360), as a PNG
//   problem TEXT          a page error, a console error, a WebGL warning of ours, a failed
//                         request, or a request for anything but the page's own two files
//   release K=V ...       the release page with ?MM_FILM_END=10: the audio context's state,
//                         buffers that started late (underruns), how far the sound is
//                         rendered ahead (lead), the heard time at the
//                         film's end, frames per second, the longest frame, the wall time
//   click K=V ...         the release page under a desktop browser's autoplay policy
//                         (below): before and after the click (the line, the audio
//                         state and clock, fullscreen), then Escape, then "play again"
//   end K=V ...           the dev page's film from ?from=T near its end: the heard time
//                         at its end, the line, and its last frame as a PNG (end_frame)
//   file TEXT             what the page says opened from file://
// Files are served by a server of its own on 127.0.0.1, which logs every
// request too.
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');
const puppeteer = require(path.join(__dirname, '..', 'tools', 'web', 'node_modules', 'puppeteer-core'));

const [build, out, times, endFrom] = process.argv.slice(2).map((arg, i) => (i < 2 ? path.resolve(arg) : arg));
const chromium = process.env.MM_CHROMIUM || '/usr/bin/chromium-headless-shell';
const report = (line) => process.stdout.write(line + '\n');

// Chromium's own notes about software rendering, not about our GL calls:
// SwiftShader's performance messages (the screenshot's ReadPixels stalls).
const allowed = [/GL Driver Message \(OpenGL, Performance/];

function serve() {
    const server = http.createServer((request, response) => {
        const file = path.join(build, decodeURIComponent(new URL(request.url, 'http://x').pathname));
        if (!file.startsWith(path.resolve(build) + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
            response.writeHead(404);
            response.end();
            return;
        }
        response.writeHead(200, {'Content-Type': file.endsWith('.html') ? 'text/html' : 'application/octet-stream'});
        response.end(fs.readFileSync(file));
    });
    return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Opens one page and watches it; `files` are the only URLs it may fetch;
// `prepare` runs in the page before its own script.
async function open(browser, url, files, prepare) {
    const page = await browser.newPage();
    if (prepare)
        await page.evaluateOnNewDocument(prepare);
    const name = url.replace(/^.*\//, '');
    page.on('pageerror', (error) => report(`problem ${name}: page error: ${error.message}`));
    page.on('console', (message) => {
        const text = message.text();
        const ours = message.type() == 'error' || /WebGL|GL_/.test(text);
        if (ours && !allowed.some((pattern) => pattern.test(text)))
            report(`problem ${name}: console ${message.type()}: ${text}`);
    });
    page.on('requestfailed', (request) => report(`problem ${name}: request failed: ${request.url()}`));
    page.on('request', (request) => {
        const bare = request.url().replace(/\?.*$/, '');
        if (!files.includes(bare))
            report(`problem ${name}: unexpected request ${request.url()}`);
    });
    await page.goto(url);
    return page;
}

async function stills(browser, base) {
    const files = [`${base}/web-dev/index.html`, `${base}/web-dev/missing-mesh-dev.dat`];
    for (const t of times.split(',')) {
        const page = await open(browser, `${base}/web-dev/index.html?t=${t}&size=640x360`, files);
        await page.waitForFunction('window.mm && mm.ended', {timeout: 60000, polling: 100});
        const png = await page.evaluate(() => document.getElementById('canvas').toDataURL('image/png'));
        const file = path.join(out, `web_still_${t}.png`);
        fs.writeFileSync(file, Buffer.from(png.replace(/^data:image\/png;base64,/, ''), 'base64'));
        report(`still ${t} ${file}`);
        await page.close();
    }
}

const releaseFiles = (base) => [`${base}/web/index.html`, `${base}/web/missing-mesh.dat`];

// Counts animation frames, and at the film's end notes where the audio
// clock is: the heard sample's time since the first buffer started.
const watch = () => {
    window.frames_seen = 0;
    window.longest_frame = 0;
    let last = performance.now();
    const count = (now) => {
        window.frames_seen++;
        window.longest_frame = Math.max(window.longest_frame, now - last);
        last = now;
        if (!(window.mm && mm.ended))
            requestAnimationFrame(count);
    };
    requestAnimationFrame(count);
};

async function release(browser, base) {
    const started = Date.now();
    const page = await open(browser, `${base}/web/index.html?MM_FILM_END=10`, releaseFiles(base));
    await page.waitForFunction('window.mm && mm.audioOut', {timeout: 60000, polling: 50});
    await page.evaluate(watch);
    const playing = Date.now();
    const state = await page.evaluate(() => mm.audio.state);
    await page.screenshot({path: path.join(out, 'web_release_page.png')});
    const end = await page.waitForFunction(() => {
        if (!mm.ended)
            return false;
        const heard = mm.audio.currentTime - (mm.audio.outputLatency || 0) - mm.audioStart - mm.audioGaps;
        return {heard, underruns: mm.underruns, lead: mm.audioLead, line: document.getElementById('line').textContent};
    }, {timeout: 60000, polling: 'raf'});
    const result = await end.jsonValue();
    const seconds = (Date.now() - playing) / 1000;
    const [frames, longest] = await page.evaluate(() => [window.frames_seen, window.longest_frame]);
    report(`release state=${state} underruns=${result.underruns} lead_ms=${result.lead * 1000} ` +
           `heard=${result.heard.toFixed(3)} ` +
           `fps=${(frames / seconds).toFixed(1)} longest_frame_ms=${longest.toFixed(0)} played=${seconds.toFixed(1)} ` +
           `wall=${((Date.now() - started) / 1000).toFixed(1)} line=${result.line.replace(/ /g, '_')}`);
    await page.close();
}

// A desktop browser's default autoplay policy, which this headless Chromium
// does not keep (it lets sound start unasked now and then, whatever the
// --autoplay-policy flag): an AudioContext made before the user has pressed
// a key or clicked starts suspended, and resume() starts it only after such
// a gesture (a trusted event, as puppeteer's mouse gives).
const gesturePolicy = () => {
    const Native = window.AudioContext;
    const nativeState = Object.getOwnPropertyDescriptor(BaseAudioContext.prototype, 'state').get;
    let activated = false;
    for (const type of ['pointerdown', 'mousedown', 'keydown', 'click'])
        window.addEventListener(type, (event) => { activated = activated || event.isTrusted; }, true);
    window.AudioContext = function (options) {
        const context = new Native(options);
        let allowed = activated;
        if (!allowed)
            context.suspend();
        Object.defineProperty(context, 'state', {get: () => (allowed ? nativeState.call(context) : 'suspended')});
        context.resume = () => {
            if (!activated)
                return new Promise(() => {});
            allowed = true;
            return Native.prototype.resume.call(context);
        };
        return context;
    };
};

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// How far the audio clock moves in `ms`, in ms.
async function clockAdvance(page, ms) {
    const from = await page.evaluate(() => audio.currentTime);
    await sleep(ms);
    return Math.round((await page.evaluate(() => audio.currentTime) - from) * 1000);
}

async function click(browser, base) {
    const page = await open(browser, `${base}/web/index.html`, releaseFiles(base), gesturePolicy);
    await page.waitForFunction(() => document.getElementById('line').textContent != 'loading', {timeout: 30000});
    await sleep(500);
    const advanced_before = await clockAdvance(page, 1500);
    const before = await page.evaluate(() => ({line: document.getElementById('line').textContent,
                                                 started: !!window.mm, state: window.audio && audio.state}));
    await page.screenshot({path: path.join(out, 'web_click_page.png')});
    await page.mouse.click(10, 10);
    await page.waitForFunction('window.mm && mm.audioOut', {timeout: 60000, polling: 50});
    const after = await page.evaluate(() => ({state: mm.audio.state, fullscreen: document.fullscreenElement ==
                                                  document.documentElement}));
    const advanced_after = await clockAdvance(page, 1000);
    await page.keyboard.press('Escape');
    await page.waitForFunction('mm.ended', {timeout: 10000, polling: 50});
    await page.waitForFunction('!document.fullscreenElement', {timeout: 5000, polling: 50}).catch(() => {});
    const last = await page.evaluate(() => ({line: document.getElementById('line').textContent,
                                             fullscreen: !!document.fullscreenElement}));
    // "play again" starts a fresh run on a fresh canvas, with sound.
    await page.evaluate(() => { window.first_run = mm; });
    await page.click('#line');
    await page.waitForFunction('window.mm != first_run && mm.audioOut', {timeout: 60000, polling: 50});
    const again = await page.evaluate(() => mm.audio.state + '_' + document.querySelectorAll('canvas').length);
    report(`click before=${before.line.replace(/ /g, '_')} started_before=${before.started} ` +
           `state_before=${before.state} clock_before_ms=${advanced_before} state_after=${after.state} ` +
           `fullscreen_after=${after.fullscreen} clock_after_ms=${advanced_after} ` +
           `after_escape=${last.line.replace(/ /g, '_')} fullscreen_after_escape=${last.fullscreen} again=${again}`);
    await page.close();
}

// The film's real end without playing it all: the dev page from ?from=T.
async function end(browser, base, from) {
    const files = [`${base}/web-dev/index.html`, `${base}/web-dev/missing-mesh-dev.dat`];
    const page = await open(browser, `${base}/web-dev/index.html?from=${from}&size=640x360`, files);
    await page.waitForFunction('window.mm && mm.audioOut', {timeout: 60000, polling: 50});
    const result = await (await page.waitForFunction(() => {
        if (!mm.ended)
            return false;
        const heard = mm.audio.currentTime - (mm.audio.outputLatency || 0) - mm.audioStart - mm.audioGaps;
        return {heard, line: document.getElementById('line').textContent};
    }, {timeout: 60000, polling: 'raf'})).jsonValue();
    // The canvas a second later: the last frame holds.
    await sleep(1000);
    const png = await page.evaluate(() => document.getElementById('canvas').toDataURL('image/png'));
    const file = path.join(out, 'web_end_frame.png');
    fs.writeFileSync(file, Buffer.from(png.replace(/^data:image\/png;base64,/, ''), 'base64'));
    report(`end from=${from} heard=${result.heard.toFixed(3)} line=${result.line.replace(/ /g, '_')} ` +
           `end_frame=${file}`);
    await page.close();
}

async function fromFile(browser) {
    const url = 'file://' + path.resolve(build, 'web', 'index.html');
    const page = await browser.newPage();
    await page.goto(url);
    await page.waitForFunction(() => document.getElementById('line').textContent != 'loading', {timeout: 10000});
    report(`file ${await page.evaluate(() => document.getElementById('line').textContent)}`);
    await page.close();
}

const launch = (args) => puppeteer.launch({executablePath: chromium, headless: 'shell',
                                           args: ['--enable-unsafe-swiftshader', '--no-sandbox', ...args]});

(async () => {
    const server = await serve();
    const base = `http://127.0.0.1:${server.address().port}`;
    let browser = await launch(['--autoplay-policy=no-user-gesture-required']);
    await stills(browser, base);
    await release(browser, base);
    await end(browser, base, endFrom);
    await browser.close();
    // A desktop browser's policy, stated (headless Chromium does not always
    // keep it: the click test's page also gets gesturePolicy).
    browser = await launch(['--autoplay-policy=document-user-activation-required']);
    await click(browser, base);
    await fromFile(browser);
    await browser.close();
    server.close();
})().catch((error) => {
    report(`problem driver: ${error.message}`);
    process.exit(1);
});
