// Editor support, tried as an editor tries it: yaml-language-server (npm) started over stdio,
// given tandem's diagram schema (`tandem schema --plugin ...`), asked for the diagnostics of
// diagrams with `plugins:`, for a hover on a block type and for completion of a block's
// parameter names.
//
// usage: node lsp_diagram_test.js TANDEM_BINARY PLUGIN_LIBRARY SCRATCH_FOLDER
// Exits 0 when every check holds, 1 with the failed checks on stderr otherwise.

'use strict';
const { spawn, execFileSync } = require('child_process');
const fs = require('fs');
const path = require('path');
const { pathToFileURL } = require('url');

const [tandem, plugin, scratch] = process.argv.slice(2);
if (!tandem || !plugin || !scratch) {
  console.error('usage: node lsp_diagram_test.js TANDEM_BINARY PLUGIN_LIBRARY SCRATCH_FOLDER');
  process.exit(2);
}
fs.mkdirSync(scratch, { recursive: true });

const failures = [];
function check(condition, what, detail) {
  if (condition) {
    console.log(`ok   ${what}`);
  } else {
    console.log(`FAIL ${what}`);
    failures.push(`${what}${detail === undefined ? '' : ': ' + detail}`);
  }
}

// --- a minimal LSP client over stdio --------------------------------------------------------

class Client {
  constructor(settings) {
    const server = require.resolve('yaml-language-server/bin/yaml-language-server');
    this.process = spawn(process.execPath, [server, '--stdio'], { stdio: ['pipe', 'pipe', 'pipe'] });
    this.settings = settings;
    this.buffer = Buffer.alloc(0);
    this.nextId = 1;
    this.pending = new Map();
    this.diagnostics = new Map();
    this.diagnosticWaiters = [];
    this.process.stdout.on('data', (chunk) => this.receive(chunk));
    this.process.stderr.on('data', () => {});
  }

  send(message) {
    const body = Buffer.from(JSON.stringify({ jsonrpc: '2.0', ...message }), 'utf8');
    this.process.stdin.write(`Content-Length: ${body.length}\r\n\r\n`);
    this.process.stdin.write(body);
  }

  request(method, params) {
    const id = this.nextId++;
    this.send({ id, method, params });
    return new Promise((resolve, reject) => this.pending.set(id, { resolve, reject }));
  }

  notify(method, params) { this.send({ method, params }); }

  receive(chunk) {
    this.buffer = Buffer.concat([this.buffer, chunk]);
    for (;;) {
      const header = this.buffer.indexOf('\r\n\r\n');
      if (header < 0) return;
      const length = Number(/Content-Length: (\d+)/i.exec(this.buffer.slice(0, header).toString())[1]);
      if (this.buffer.length < header + 4 + length) return;
      const message = JSON.parse(this.buffer.slice(header + 4, header + 4 + length).toString('utf8'));
      this.buffer = this.buffer.slice(header + 4 + length);
      this.dispatch(message);
    }
  }

  dispatch(message) {
    if (message.id !== undefined && message.method === undefined) {
      const waiter = this.pending.get(message.id);
      this.pending.delete(message.id);
      if (waiter) message.error ? waiter.reject(message.error) : waiter.resolve(message.result);
      return;
    }
    if (message.method === 'workspace/configuration') {
      const result = message.params.items.map((item) =>
        item.section === 'yaml' ? this.settings.yaml : item.section ? null : this.settings);
      this.send({ id: message.id, result });
    } else if (message.method === 'textDocument/publishDiagnostics') {
      this.diagnostics.set(message.params.uri, message.params.diagnostics);
      this.diagnosticWaiters = this.diagnosticWaiters.filter((w) => !w(message.params));
    } else if (message.id !== undefined) {
      this.send({ id: message.id, result: null });  // client/registerCapability and the like
    }
  }

  /// The diagnostics of `uri` once the server has published them after its schema loaded.
  diagnosticsOf(uri, settle = (list) => true) {
    return new Promise((resolve) => {
      const done = (params) => {
        if (params.uri !== uri || !settle(params.diagnostics)) return false;
        resolve(params.diagnostics);
        return true;
      };
      this.diagnosticWaiters.push(done);
    });
  }

  async start() {
    await this.request('initialize', {
      processId: process.pid,
      rootUri: pathToFileURL(scratch).href,
      capabilities: {
        textDocument: {
          hover: { contentFormat: ['markdown', 'plaintext'] },
          completion: { completionItem: { snippetSupport: false } },
          publishDiagnostics: {},
        },
        workspace: { configuration: true },
      },
    });
    this.notify('initialized', {});
    this.notify('workspace/didChangeConfiguration', { settings: this.settings });
  }

  open(uri, text) {
    this.notify('textDocument/didOpen', { textDocument: { uri, languageId: 'yaml', version: 1, text } });
  }

  stop() { this.process.kill(); }
}

function withTimeout(promise, seconds, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`no answer within ${seconds} s: ${what}`)), seconds * 1000);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/// The position of the first `needle` in `text`, `offset` characters into it.
function positionOf(text, needle, offset = 0) {
  const at = text.indexOf(needle);
  const before = text.slice(0, at + offset).split('\n');
  return { line: before.length - 1, character: before[before.length - 1].length };
}

function schemaFile(name, args) {
  const file = path.join(scratch, name);
  fs.writeFileSync(file, execFileSync(tandem, ['schema', ...args]));
  return file;
}

// --- the diagrams -----------------------------------------------------------------------------

const pluginDiagram = `name: with_plugin
plugins: [${JSON.stringify(plugin)}]
blocks:
  src: {type: stpe, time: 0.1}
  g: {type: gain, kk: 2}
  s: {type: test_scale, k: 3}
wires:
  - src.y -> g.u
`;

const hoverDiagram = `name: hover
blocks:
  src:
    type: step
    time: 0.5
  g:
    type: gain
    k: 2
wires:
  - src.y -> g.u
`;

const completionDiagram = `name: completion
blocks:
  g:
    type: gain
    
`;

async function session(schema, documents) {
  const schemaUri = pathToFileURL(schema).href;
  const client = new Client({ yaml: { validate: true, hover: true, completion: true,
                                      schemas: { [schemaUri]: ['*.yaml'] } } });
  await withTimeout(client.start(), 20, 'initialize');
  const results = {};
  for (const [name, text] of Object.entries(documents)) {
    const uri = pathToFileURL(path.join(scratch, name)).href;
    const diagnostics = client.diagnosticsOf(uri);
    client.open(uri, text);
    results[name] = { uri, text, diagnostics: await withTimeout(diagnostics, 20, `diagnostics of ${name}`) };
  }
  return { client, results };
}

function messages(diagnostics) {
  return diagnostics.map((d) => `${d.range.start.line + 1}:${d.range.start.character + 1} ${d.message}`);
}

function at(diagnostics, text, needle) {
  const { line } = positionOf(text, needle);
  return diagnostics.filter((d) => d.range.start.line === line);
}

async function main() {
  // 1. With the plugin's blocks in the schema, a diagram with `plugins:` is checked fully.
  const closed = schemaFile('schema_with_plugin.json', ['--plugin', plugin]);
  {
    const { client, results } = await session(closed, { 'plugin_diagram.yaml': pluginDiagram });
    const { text, diagnostics } = results['plugin_diagram.yaml'];
    const all = messages(diagnostics).join('; ');
    check(at(diagnostics, text, 'stpe').length > 0,
          'with --plugin: a misspelt built-in type in a diagram with plugins: is flagged', all);
    check(at(diagnostics, text, 'kk: 2').length > 0,
          'with --plugin: a misspelt parameter of a built-in type is flagged', all);
    check(at(diagnostics, text, 'type: test_scale').length === 0,
          "with --plugin: the plugin's own type is accepted", all);
    client.stop();
  }

  // 2. Without it, such a diagram's types cannot be told from misspelt ones, but the known
  //    types' parameters are still checked (what the README says).
  const open = schemaFile('schema.json', []);
  {
    const { client, results } = await session(open, { 'plugin_diagram.yaml': pluginDiagram });
    const { text, diagnostics } = results['plugin_diagram.yaml'];
    const all = messages(diagnostics).join('; ');
    check(at(diagnostics, text, 'stpe').length === 0,
          'without --plugin: an unknown type in a diagram with plugins: passes', all);
    check(at(diagnostics, text, 'kk: 2').length > 0,
          'without --plugin: a misspelt parameter of a built-in type is still flagged', all);
    client.stop();
  }

  // 3. Hover on a type shows that type, its ports and its parameters, not the list of types.
  {
    const { client, results } = await session(open, { 'hover.yaml': hoverDiagram,
                                                      'completion.yaml': completionDiagram });
    const hover = results['hover.yaml'];
    check(hover.diagnostics.length === 0, 'a right diagram has no diagnostics',
          messages(hover.diagnostics).join('; '));
    const answer = await withTimeout(client.request('textDocument/hover', {
      textDocument: { uri: hover.uri }, position: positionOf(hover.text, 'type: step', 8) }),
    20, 'hover');
    const shown = answer && answer.contents ?
      (typeof answer.contents === 'string' ? answer.contents : answer.contents.value || '') : '';
    check(shown.includes('**step**'), 'hover on `type: step` names the step type', shown);
    check(shown.includes('`y`') && /Outputs/.test(shown), 'hover shows the ports', shown);
    check(shown.includes('`time`') && shown.includes('`before`') && shown.includes('`after`'),
          'hover shows the parameters', shown);
    check(!shown.includes('**sine**') && !shown.includes('multiport_switch'),
          'hover does not list the other types', shown);

    // 4. Completion of a block's parameter names in block style.
    const completion = results['completion.yaml'];
    const list = await withTimeout(client.request('textDocument/completion', {
      textDocument: { uri: completion.uri },
      position: { line: completion.text.split('\n').length - 2, character: 4 } }), 20, 'completion');
    const labels = (Array.isArray(list) ? list : (list && list.items) || []).map((item) => item.label);
    check(labels.includes('k') && labels.includes('period'),
          "completion in a gain block offers 'k' and 'period'", labels.join(', '));
    check(!labels.includes('time'), "completion does not offer another type's parameters",
          labels.join(', '));
    client.stop();
  }

  // 5. "Did you mean" counts a swap of two letters as one edit.
  const stpe = path.join(scratch, 'stpe.yaml');
  fs.writeFileSync(stpe, 'blocks:\n  src: {type: stpe}\n');
  let err = '';
  try {
    execFileSync(tandem, ['check', stpe], { stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (error) {
    err = error.stderr.toString();
  }
  check(err.includes("did you mean 'step'?"), "tandem check suggests 'step' for 'stpe'", err.trim());
}

main().then(() => {
  if (failures.length) {
    console.error(failures.join('\n'));
    process.exit(1);
  }
}, (error) => {
  console.error(error.stack || String(error));
  process.exit(1);
});
